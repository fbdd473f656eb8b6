// demCore calibration: axisymmetric (r, z) coarse-graining of snapshots
// (Goldhirsch 2010; Weinhart, Thornton, Luding & Bokhove 2012), as used by
// the paper's Sec. 2.3 (47 x 47 toroidal bins, time average over snapshots).
//
// Toroidal kernel. A particle i at (r_i, phi_i, z_i) of a wedge of angle Phi
// (periodic in phi; Phi = 2 pi for a full ring) contributes
//
//     psiT_i(r, z) = psi(r - r_i, z - z_i) / (Phi r_i)
//
// with psi the planar kernel of cgKernel.hpp. CHOICE (the paper gives no
// formula): dividing by the SOURCE radius r_i makes int psiT_i Phi r dr dz = 1
// exactly (mass is conserved) and reproduces a uniform density and any
// linear field exactly; its r-derivative is psi_r / (Phi r_i).
//
// Fields (time averages over the chosen snapshots, sums over free particles
// unless includeFixed; vectors and tensors in the cylindrical basis
// (e_r, e_phi, e_z) of the particle or of the point on the branch line):
//   n   = sum psiT_i                       number density [1/m^3]
//   rho = sum m_i psiT_i                   mass density [kg/m^3]
//   nu  = sum V_i psiT_i                   solid fraction, V_i = 4/3 pi R_i^3
//   j   = sum m_i v_i psiT_i,  u = j/rho   velocity (u_r, u_phi, u_z)
//   omega = sum m_i (v_phi,i / r_i) psiT_i / rho   angular velocity [rad/s]
//   sigma_k = sum m_i v_i v_i psiT_i - rho u u     kinetic stress
//   sigma_c = sum_c f_c b_c int_0^1 psiT(x_i - s b_c) ds   contact stress
// The contact stress is spread along the branch vector b_c = x_i - x_j
// (for a wall contact: x_i - contact point), each pair once, f_c the force
// on i; compressive stress is positive (snapshot-layout.md). The line
// integral is a midpoint rule with steps of at most cutoff/12 (w/4 for the
// Gaussian's default cut-off), each point projected on its own basis.
//
// Shear rate, the PAPER's definition (physics.md Sec. 2, Eq. (s_r)):
//   gammaDot = 1/2 sqrt((du_phi/dr - u_phi/r)^2 + (du_phi/dz)^2)
//            = r/2 |grad omega|          (u_phi = r omega)
// CHOICE: evaluated from the analytic kernel gradient of the coarse-grained
// angular velocity omega, so a rigid rotation gives gammaDot = 0 exactly for
// any kernel width (the gradient of j_phi/rho would carry an O(w^2/r^2) Omega
// error).
#pragma once

#include "cg/cgKernel.hpp"
#include "io/snapshotFile.hpp"

#include "rheologyCore.H"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

constexpr double notSet = std::numeric_limits<double>::quiet_NaN();

//- Which shear stress the friction mu = tau/p (and eta* = eta(tau)) uses:
//    deviatoric   tau = sqrt(s:s/2), s the deviator of sym(sigma)
//    shearPlanes  tau_sp = sqrt(sigma_rphi^2 + sigma_zphi^2) of sym(sigma),
//                 basis (e_r, e_phi, e_z): the stress on the flow's own shear
//                 planes (the largest phi-traction on a plane containing
//                 e_phi), conjugate to the paper's gammaDot of Eq. (s_r)
//  For u = u_phi(r, z) e_phi the strain rate has only rphi and zphi
//  components, so a continuum with sigma_dev = 2 eta D has tau = tau_sp;
//  the DEM's normal-stress differences (and sigma_rz) add to tau only.
enum class ShearStress
{
    deviatoric,
    shearPlanes
};

//- "deviatoric" or "shearPlanes"; otherwise std::invalid_argument
//  "<what> = '<name>' is not known: allowed deviatoric, shearPlanes", what
//  naming the option or key the value came from
ShearStress shearStressFromName
(
    const std::string& name,
    const std::string& what = "shearStress"
);
std::string shearStressName(ShearStress s);

//- sqrt(s:s/2), s the deviator of sym(sigma)
double deviatoricShearStress(const Eigen::Matrix3d& sigma);

//- sqrt(sym_rphi^2 + sym_zphi^2), sym = (sigma + sigma^T)/2, basis (r, phi, z)
double shearPlaneStress(const Eigen::Matrix3d& sigma);

struct CgSettings
{
    std::size_t nr = 47;
    std::size_t nz = 47;
    //- Grid range; NaN: from the free particles of the first snapshot
    double rLo = notSet, rHi = notSet, zLo = notSet, zHi = notSet;

    KernelType kernel = KernelType::gaussian;
    double width = notSet;       //!< NaN: the mean free-particle radius
    double cutoff = notSet;      //!< NaN: 3 width

    double tStart = -std::numeric_limits<double>::infinity();
    double tEnd = std::numeric_limits<double>::infinity();
    std::size_t stride = 1;      //!< every stride-th snapshot of the window

    double wedgeAngle = notSet;  //!< [rad]; NaN: parameters or estimate
    bool includeFixed = false;   //!< count fixed particles in n, rho, j

    // Material and run inputs; NaN: from /parameters (see cg-layout.md)
    double stiffness = notSet;           //!< k [N/m]
    double gravity = notSet;             //!< |g| [m/s^2]
    double surfaceTension = notSet;      //!< sigma [N/m]
    double contactAngle = notSet;        //!< theta [rad]
    double rotationRate = notSet;        //!< Omega [rev/s]
    double fillHeight = notSet;          //!< H [m]

    // Analysis region (the paper's exclusion of walls and surface, Sec. 4:
    // r < 0.045, r > 0.105, z < 0.004, z > 0.035 m). NaN: CHOICE, the
    // paper's region scaled to the run's geometry when /parameters has it,
    //   r > R_i + 0.318 (R_o - R_i),  r < R_o - 2.27 d,
    //   z > 1.82 d,                   z < H - 2.27 d
    // (exactly the paper's numbers for its cell, d = 2.2 mm), else the
    // paper's absolute values
    double excludeRBelow = notSet;
    double excludeRAbove = notSet;
    double excludeZBelow = notSet;
    double excludeZAbove = notSet;
    double centreFraction = 0.8;     //!< shear-band centre: > 0.8 max(z)
    double criticalFraction = 0.1;   //!< critical state: > 0.1 max(z)
    double bedSolidFraction = 0.25;  //!< cells counted in p_mean of Bo_g
    double emptySolidFraction = 0.01;//!< below: no derived values

    //- The shear stress of mu and eta* (see ShearStress).
    //  CHOICE: shearPlanes (physics.md Sec. 2 writes sqrt(s:s/2)). The fit's
    //  mu goes to the OpenFOAM model, nu = mu p/(rho strainRate): there the
    //  stress 2 rho nu D lies on the shear planes of this flow, magnitude
    //  mu p, and only sigma_rphi, sigma_zphi carry the torque through the
    //  cell. With tau_sp the continuum carries the DEM's shear-plane stress
    //  at the DEM's rate; with sqrt(s:s/2) it would carry the DEM's normal-
    //  stress differences and sigma_rz as extra shear, which no scalar
    //  viscosity can put where the DEM has them. The paper (Sec. 2.3) defines
    //  mu = tau/p, "the ratio of shear to normal stress", and eta =
    //  tau/gammaDot with gammaDot of the rphi and zphi rates only (Eq. (s_r));
    //  it writes no tensor formula for tau (it cites Singh et al. 2015). And
    //  sqrt(s:s/2) adds the noise of six more components in quadrature: on
    //  the quick cell (dry) its excess at the band centre fell from 0.0077
    //  to 0.0038 when the window grew from 35 to 100 snapshots (demCore/
    //  README.md). "deviatoric" stays available (--shear-stress, [cg]).
    ShearStress shearStress = ShearStress::shearPlanes;
    //- Time slices kept for resampling (block bootstrap, decorrelation
    //  time): the window's snapshots in at most this many contiguous groups
    //  of nearly equal size; 0: none kept
    std::size_t maxTimeSlices = 64;

    //- The window starts at the run's detected steady state
    //  (steadyState.hpp; at least tStart): cg --steady-start, a campaign's
    //  [cg] tStart = "auto"
    bool steadyStart = false;
};

//- The sums of the coarse-graining per time slice (a contiguous group of
//  the window's snapshots). The fields are ratios of these sums, so a
//  resample in time (each slice taken w_s times) is coarse-grained exactly
//  like a run of those snapshots: resampleInTime(). Stored in cg.h5 as
//  32-bit floats (/slices, cg-layout.md).
struct CgTimeSlices
{
    //- Components per cell: n, m, dm/dr, dm/dz, vol, w, dw/dr, dw/dz,
    //  j (3), sum m v v (6: rr rp rz pp pz zz), contact f b (symmetric
    //  part, 6, same order)
    static constexpr std::size_t nComponents = 23;
    std::size_t nSlices = 0;
    std::size_t cells = 0;
    std::vector<double> nSnapshots;      //!< [nSlices]
    std::vector<double> tFirst, tLast;   //!< [nSlices] first, last snapshot
    std::vector<double> sums;            //!< [nSlices][nComponents][cells]
    bool empty() const { return nSlices == 0; }
};

//- The decorrelation of the coarse-grained fields over the window
//  (decorrelationTime()): integrated autocorrelation times of mu and of
//  the shear rate, in slices, from the slices' own fields
struct CgDecorrelation
{
    double tauMu = 0;          //!< [slices]
    double tauGammaDot = 0;    //!< [slices]
    double sliceDuration = 0;  //!< [s] mean time between slice centres
    std::size_t cells = 0;     //!< cells in the average (critical state)
    std::size_t window = 0;    //!< summation window (Sokal) [slices]
    double tauSlices() const { return std::max(tauMu, tauGammaDot); }
    double seconds() const { return tauSlices()*sliceDuration; }
};

//- Check the settings; "" or a message naming the setting, value, range
std::string validate(const CgSettings& s);

//- Everything cg computes; arrays are [nz][nr] row-major, index iz*nr + ir
struct CgResult
{
    std::vector<double> r, z;
    std::size_t nr = 0, nz = 0;
    std::size_t index(std::size_t iz, std::size_t ir) const
    {
        return iz*nr + ir;
    }

    // provenance and inputs
    std::string source;
    std::string creatorVersion;
    std::string config;
    std::size_t nSnapshots = 0;
    double tFirst = 0, tLast = 0;
    KernelType kernel = KernelType::gaussian;
    double width = 0, cutoff = 0, wedgeAngle = 0;
    granular::rheology::MaterialProperties material;
    double surfaceTension = 0, contactAngle = 0, rotationRate = 0;
    double fillHeight = 0;
    bool includeFixed = false;
    CgSettings settings;

    // fields
    std::vector<double> numberDensity, density, solidFraction;
    std::vector<Eigen::Vector3d> velocity;
    std::vector<double> angularVelocity, dOmegaDr, dOmegaDz;
    std::vector<Eigen::Matrix3d> stressKinetic, stressContact, stress;

    // derived (NaN where undefined)
    std::vector<double> gammaDot, p, tau, mu, I, pStar, pgStar, Bo, etaStar;
    std::vector<std::int8_t> included, bandCentre, criticalState;
    std::vector<double> gammaDotMax;     //!< [nz]
    double pMean = 0;
    double globalBondNumber = 0;         //!< Bo_g, Eq. (Bo_g)
    std::size_t nCentre = 0, nCritical = 0, nIncluded = 0;

    //- Per-slice sums (empty: none kept, or an older cg.h5)
    CgTimeSlices slices;
    //- With settings.steadyStart: the detection's line (else empty)
    std::string steadyStateMessage;
    // the stress on the shear planes (NaN where undefined); tau above stays
    // sqrt(s:s/2), mu and etaStar follow settings.shearStress
    std::vector<double> tauShearPlanes, muShearPlanes;
    //- decorrelationTime() of this result, set by the cg stage of a run
    //  (coarseGrainRun, io/cgOutput.hpp) and reused by the fit's errors;
    //  empty: computed where needed (a cg.h5 read back, a test's result)
    std::optional<CgDecorrelation> decorrelation;
};

//- cg bins a split-bottom cell in (r, z) around its axis: throw (naming
//  the file, "nothing written") for what it would bin wrongly without a
//  word: a periodic box (no axis), or a wedge angle wedgeDeg [deg] given
//  (not NaN) that differs from the run's (it scales every density and
//  stress)
void checkCoarseGrainingApplies(const SnapshotFile& file, double wedgeDeg);

//- Coarse-grain the snapshots of one file; throws with the file name. Its
//  steps: selectWindow (cgWindow.hpp), gridOverParticles (cgGrid.hpp),
//  accumulateWindow (cgAccumulate.hpp), fieldsFromSums and deriveRheology
//  (cgDerive.hpp); the run's material and inputs come from /parameters
CgResult coarseGrain(const SnapshotFile& file, const CgSettings& settings);

//- Derived quantities and band flags from the fields (called by
//  coarseGrain(); public for tests and for re-deriving with new settings)
void deriveRheology(CgResult& res);

//- The run coarse-grained over its slices taken weight[s] times each
//  (weights >= 0, not all 0): fields and derived values of the resample;
//  the slices are not copied. Throws std::invalid_argument without slices
//  or for a weight vector of the wrong size
CgResult resampleInTime
(
    const CgResult& res,
    const std::vector<double>& weight
);

//- Integrated autocorrelation times of mu and gammaDot over the slices,
//  averaged over the critical-state cells of res (cells with a finite
//  value in every slice): tau = 1 + 2 sum_{k=1}^{M} rho(k) of the mean
//  normalised autocorrelation rho, with Sokal's window (the smallest M with
//  M >= 5 tau(M), at most nSlices/2). Zero cells or fewer than 4 slices:
//  all zero
CgDecorrelation decorrelationTime(const CgResult& res);
//- mu(deviatoric) - mu(shear planes) over a set of cells
struct MuDifference
{
    std::size_t n = 0;
    double mean = 0;     //!< mean of tau/p - tau_sp/p
    double spread = 0;   //!< its standard deviation over the cells
    double meanDeviatoric = 0, meanShearPlanes = 0;   //!< the two mu's means
};

struct ShearStressComparison
{
    MuDifference centre;    //!< band-centre cells
    MuDifference outside;   //!< included cells outside the band centre
};

//- The two definitions of mu compared over the included cells
ShearStressComparison compareShearStresses(const CgResult& res);

//- One line: the comparison, and which one mu uses
std::string describeShearStresses(const CgResult& res);

} // namespace calibration
} // namespace demcore
