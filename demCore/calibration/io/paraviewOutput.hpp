// demCore calibration: ParaView files (VTK XML) of a run and of its
// coarse-graining, written by `demCore paraview`:
//
//   DIR/run.pvd                  the time series, one step to open: per
//                                snapshot (timestep = its time) part 0 the
//                                particles, part 1 the walls, part 2 the
//                                contacts (with --contacts)
//   DIR/particles_NNNNNNNN.vtp   PolyData, one vertex per particle; point
//                                data radius [m], velocity [m/s],
//                                angularVelocity [rad/s], kind (0 free,
//                                1 fixed at rest, 2 fixed moving), id;
//                                field data TimeValue [s]
//   DIR/walls.vtp                the smooth geometric walls as polygons;
//                                cell data wall (index in /walls/name),
//                                moving (1: rotates with Omega)
//   DIR/contacts_NNNNNNNN.vtp    one line per contact record from x_i to
//                                x_i - b (j's centre as seen from i, or the
//                                wall contact point); cell data force [N]
//                                (on i from j), normalForce [N] (f.b/|b|,
//                                > 0 repulsive), bridge, j (>= 0 particle,
//                                -1 - w wall w)
//   cg.vts                       StructuredGrid of a cg.h5 (one window):
//                                the (r, z) cell centres as points (r, 0, z)
//                                of the plane phi = 0, nr x 1 x nz, x = r
//                                fastest (the cg's [nz, nr] order); point
//                                data: the scalar fields and derived values
//                                of cg.h5, velocityCylindrical (u_r, u_phi,
//                                u_z) and the flags; field data tFirst,
//                                tLast [s]
//
// Arrays are binary (base64 of a UInt64 byte count and the little-endian
// values, VTK's "binary" format): NaN (empty cells) survives, which VTK's
// ASCII parser does not read. Layout notes for ParaView: Glyph filter,
// Sphere, Scale Array radius, Scale Factor 2 draws the particles.
#pragma once
#include "cg/coarseGraining.hpp"
#include "io/snapshotFile.hpp"

#include <filesystem>
#include <string>

namespace demcore
{
namespace calibration
{

struct ParaviewOptions
{
    bool contacts = false;    //!< also contacts_*.vtp
    std::size_t every = 1;    //!< every n-th snapshot (>= 1)
};

//- The series of a snapshot file into dir (created); returns the number of
//  snapshots written. Throws with the file name on a read or write error.
std::size_t writeParaviewSeries
(
    const SnapshotFile& file,
    const std::filesystem::path& dir,
    const ParaviewOptions& options
);

//- One coarse-graining (cg.h5's content) as a StructuredGrid file
void writeCgVts(const CgResult& cg, const std::filesystem::path& path);

//- `demCore paraview`: input a run folder (its snapshots.h5 and cg.h5), a
//  snapshots.h5 or a cg.h5; output the folder (default: the input's
//  folder/paraview). Prints one line per file written; throws with the
//  file name
void writeParaview
(
    const std::string& input,
    const std::string& output,
    const ParaviewOptions& options
);

} // namespace calibration
} // namespace demcore
