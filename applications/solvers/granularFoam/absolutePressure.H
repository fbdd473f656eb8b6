// The absolute pressure [Pa] for the rheology and the output,
// p = rho_bulk (p_rgh + g.h); in a closed domain its level is pRefValue [Pa]
// in pRefCell, and p_rgh follows
p = rhoBulk*(p_rgh + gh);

if (p_rgh.needReference())
{
    p += dimensionedScalar
    (
        "p",
        p.dimensions(),
        pRefValue - getRefCellValue(p, pRefCell)
    );
    p_rgh = p/rhoBulk - gh;
}
