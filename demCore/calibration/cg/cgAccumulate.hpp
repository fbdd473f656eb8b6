// demCore calibration, coarse-graining step 3 of 4: the sums over particles
// and contacts (the formulas: coarseGraining.hpp).
//
// A snapshot adds to every cell within the kernel's cut-off, per free
// particle (or every particle with includeFixed) of mass m, volume V,
// cylindrical velocity v and angular velocity w = v_phi/r at (r_i, z_i):
//   n += psiT, m += m psiT, dm/dr, dm/dz += m dpsiT, vol += V psiT,
//   w += m w psiT, dw/dr, dw/dz += m w dpsiT, j += m psiT v, mvv += m psiT v v
// with psiT = psi/(Phi r_i); per contact f (x) b spread along the branch
// line (midpoint rule, steps of at most cutoff/12), each point in its own
// basis. Snapshots are grouped into time slices (CgTimeSlices), whose sums
// are kept for resampling.
#pragma once

#include "cg/cgGrid.hpp"
#include "cg/cgKernel.hpp"
#include "cg/coarseGraining.hpp"

#include <Eigen/Core>

#include <vector>

namespace demcore
{
namespace calibration
{

//- The sums of the coarse-graining on the grid (over snapshots)
struct CgSums
{
    std::vector<double> n, m, dmdr, dmdz, vol, w, dwdr, dwdz;
    std::vector<Eigen::Vector3d> j;
    std::vector<Eigen::Matrix3d> mvv, contact;

    explicit CgSums(std::size_t cells);

    std::size_t cells() const { return n.size(); }
    void clear() { *this = CgSums(cells()); }
    void add(const CgSums& o);

    //- Append these sums as one slice to out ([component][cell], the
    //  CgTimeSlices order)
    void pack(std::vector<double>& out) const;

    //- Add weight times a packed slice
    void addPacked(const double* p, double weight);
};

//- Add one snapshot's particles and contacts to sums
void accumulateSnapshot
(
    const Snapshot& snap,
    const ParticleTable& particles,
    const CgGrid& grid,
    const CgKernel& kernel,
    double wedgeAngle,
    bool includeFixed,
    CgSums& sums
);

//- The sums over the window's snapshots (first: its first snapshot, already
//  read); with maxTimeSlices > 0 the window is cut into at most that many
//  slices (snapshot k in slice k nSlices/nSnapshots), whose sums go to slices
CgSums accumulateWindow
(
    const SnapshotFile& file,
    const std::vector<SnapshotEntry>& window,
    const Snapshot& first,
    const CgGrid& grid,
    const CgKernel& kernel,
    double wedgeAngle,
    const CgSettings& settings,
    CgTimeSlices& slices
);

} // namespace calibration
} // namespace demcore
