// rheologyTable: print the generalized rheology at the paper's appendix
// coefficients for the paper's particles (d = 2.2 mm, rho = 2000 kg/m^3,
// k = 120 N/m, g = 9.81 m/s^2, theta = 20 deg).
//
//     rheologyTable [sigma [gammaDot]]
//
// sigma: surface tension [N/m] (default 0.1); gammaDot: the paper's shear
// rate [1/s] (default 0.05, about the split-bottom band centre).

#include "rheologyCore.H"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace granular::rheology;

int main(int argc, char* argv[])
{
    double sigma = 0.1, gammaDot = 0.05;
    try
    {
        if (argc > 1) sigma = std::stod(argv[1]);
        if (argc > 2) gammaDot = std::stod(argv[2]);
    }
    catch (const std::exception&)
    {
        std::fprintf(stderr, "usage: rheologyTable [sigma [gammaDot]] (numbers)\n");
        return 2;
    }
    if (sigma < 0 || !(gammaDot > 0))
    {
        std::fprintf(stderr, "rheologyTable: need sigma >= 0 and gammaDot > 0\n");
        return 2;
    }

    const Coefficients c;
    const MaterialProperties m = MaterialProperties::paper(sigma);
    const GeneralizedMuI model(c, Corrections(), m);
    const ShearRate g = ShearRate::fromPaperDefinition(gammaDot);

    std::printf("Generalized mu(I, p*, pg*, Bo), Roy, Luding & Weinhart (2017), "
                "appendix coefficients\n");
    std::printf("  mu_o=%g mu_inf=%g I_o=%g beta=%g p_o*=%g a'=%g pg_o*=%g "
                "alpha_1=%g I*=%g a=%g\n",
                c.mu_o, c.mu_inf, c.I_o, c.beta, c.pStar_o, c.aPrime,
                c.pgStar_o, c.alpha_1, c.IStar, c.a);
    std::printf("  d=%g m rho=%g kg/m3 k=%g N/m g=%g m/s2 sigma=%g N/m "
                "f_c_max=%.4e N gammaDot=%g 1/s\n\n",
                m.d, m.rho, m.k, m.g, sigma, m.capillaryForceMax, gammaDot);
    std::printf("%10s %11s %11s %9s %9s %9s %9s %11s %11s\n",
                "p [Pa]", "I", "p*", "pg*", "Bo", "mu", "tau [Pa]", "eta [Pa s]",
                "eta*");
    for (double p : {0.1, 1.0, 5.0, 20.0, 50.0, 100.0, 200.0, 400.0})
    {
        const Evaluation e = model.evaluate(g, p);
        std::printf("%10.3g %11.4e %11.4e %9.4g %9.4g %9.5f %9.4g %11.4e %11.4e\n",
                    p, e.state.I, e.state.pStar, e.state.pgStar, e.state.Bo,
                    e.mu, e.shearStress, e.eta, e.etaStar);
    }
    return 0;
}
