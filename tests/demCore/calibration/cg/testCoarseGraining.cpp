// Coarse-graining against hand computations (issue 5): density and velocity
// of a uniform lattice, kernel mass conservation, the stress of one known
// contact (and of one wall contact), a static bed under gravity (hydrostatic
// pressure), rigid rotation (gammaDot = 0) and a differential rotation
// (gammaDot = r |d omega/dr| / 2, the paper's half-rate convention).
#include "io/cgOutput.hpp"
#include "cg/coarseGraining.hpp"
#include "syntheticSnapshots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace demcore::calibration;
using synthetic::pi;
using synthetic::Vec;

namespace
{

const double wedge = pi/6;   // the paper's 30 degree wedge

// x, y, z of cylindrical (r, phi, z)
Vec cart(double r, double phi, double z)
{
    return {r*std::cos(phi), r*std::sin(phi), z};
}

// v of cylindrical components at angle phi
Vec cylVel(double phi, double ur, double uphi, double uz)
{
    return {ur*std::cos(phi) - uphi*std::sin(phi),
            ur*std::sin(phi) + uphi*std::cos(phi), uz};
}

synthetic::Run baseRun()
{
    synthetic::Run run;
    run.parameters = {{"k", 120.0}, {"g", 9.81}, {"sigma", 0.0},
                      {"Omega", 0.01}, {"wedgeAngle", wedge}};
    return run;
}

// Simple cubic lattice (spacing a) clipped to the wedge annulus sector
void lattice
(
    synthetic::Run& run, synthetic::Frame& fr, double a, double R,
    double r0, double r1, double z0, double z1, double rhoP
)
{
    const int nx = static_cast<int>(std::ceil(r1/a)) + 1;
    for (int k = 0; z0 + (k + 0.5)*a < z1; ++k)
    {
        for (int ix = 0; ix <= nx; ++ix)
        {
            for (int iy = 0; iy <= nx; ++iy)
            {
                const double x = (ix + 0.5)*a, y = (iy + 0.5)*a;
                const double r = std::hypot(x, y);
                const double phi = std::atan2(y, x);
                if (r < r0 || r > r1 || phi < 0 || phi >= wedge) continue;
                run.addParticle(R, rhoP);
                fr.position.push_back({x, y, z0 + (k + 0.5)*a});
                fr.velocity.push_back({0, 0, 0});
            }
        }
    }
}

CgSettings settingsFor(double r0, double r1, double z0, double z1,
                       std::size_t nr, std::size_t nz, double w)
{
    CgSettings s;
    s.rLo = r0; s.rHi = r1; s.zLo = z0; s.zHi = z1;
    s.nr = nr; s.nz = nz; s.width = w;
    s.excludeRBelow = r0; s.excludeRAbove = r1;
    s.excludeZBelow = z0; s.excludeZAbove = z1;
    return s;
}

// Independent planar Gaussian (truncated at 3w, renormalised)
double gauss2(double dr, double dz, double w)
{
    const double q2 = dr*dr + dz*dz;
    if (q2 >= 9*w*w) return 0;
    return std::exp(-q2/(2*w*w))/(2*pi*w*w*(1 - std::exp(-4.5)));
}

} // namespace


TEST(CgKernel, PlanarNormalisationBothKernels)
{
    for (KernelType t : {KernelType::gaussian, KernelType::lucy})
    {
        const CgKernel k(t, 1.0, 3.0);
        double s = 0;
        const double h = 0.01;
        for (double x = -3 + h/2; x < 3; x += h)
            for (double y = -3 + h/2; y < 3; y += h)
                s += k.value(x, y)*h*h;
        EXPECT_NEAR(s, 1.0, 1e-4) << kernelTypeName(t);
        // gradient against a central difference
        double p, gx, gy;
        k.valueAndGradient(0.7, -0.4, p, gx, gy);
        const double e = 1e-6;
        EXPECT_NEAR(gx, (k.value(0.7 + e, -0.4) - k.value(0.7 - e, -0.4))/(2*e),
                    1e-6);
        EXPECT_NEAR(gy, (k.value(0.7, -0.4 + e) - k.value(0.7, -0.4 - e))/(2*e),
                    1e-6);
    }
    EXPECT_THROW(CgKernel(KernelType::gaussian, -1, 3), std::invalid_argument);
    EXPECT_THROW(kernelTypeFromName("box"), std::invalid_argument);
}


TEST(CoarseGraining, UniformLatticeDensityAndVelocity)
{
    const double a = 2e-3, R = 0.9e-3, rhoP = 2000;
    synthetic::Run run = baseRun();
    synthetic::Frame fr;
    lattice(run, fr, a, R, 0.03, 0.09, 0.0, 0.03, rhoP);
    // uniform cylindrical velocity (u_r, u_phi, u_z) = (1, 2, -3) mm/s
    for (std::size_t i = 0; i < fr.position.size(); ++i)
    {
        const double phi = std::atan2(fr.position[i][1], fr.position[i][0]);
        fr.velocity[i] = cylVel(phi, 1e-3, 2e-3, -3e-3);
    }
    run.frames.push_back(fr);
    const std::string file = synthetic::tempName("lattice");
    synthetic::write(run, file);

    const SnapshotFile sf(file);
    ASSERT_EQ(sf.particles().size(), fr.position.size());
    const CgResult res =
        coarseGrain(sf, settingsFor(0.03, 0.09, 0.0, 0.03, 30, 15, 2e-3));

    // A Cartesian lattice clipped to a sector has the density 1/a^3 on
    // average; locally the clipping at the sector's sides makes it
    // fluctuate by about a / (r Phi) per ring: each cell within 2.5 %, the
    // mean over the interior within 0.5 %.
    const double m = rhoP*4.0/3.0*pi*R*R*R;
    const double n0 = 1/(a*a*a);
    int checked = 0;
    double meanN = 0;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const double r = res.r[ir], z = res.z[iz];
            if (r < 0.04 || r > 0.08 || z < 0.008 || z > 0.022) continue;
            const std::size_t c = res.index(iz, ir);
            EXPECT_NEAR(res.numberDensity[c]/n0, 1.0, 0.025) << r << " " << z;
            EXPECT_NEAR(res.density[c]/(m*n0), res.numberDensity[c]/n0,
                        1e-12);
            EXPECT_NEAR(res.solidFraction[c]/(4.0/3.0*pi*R*R*R),
                        res.numberDensity[c], 1e-6*n0);
            meanN += res.numberDensity[c]/n0;
            EXPECT_NEAR(res.velocity[c](0), 1e-3, 1e-12);
            EXPECT_NEAR(res.velocity[c](1), 2e-3, 1e-12);
            EXPECT_NEAR(res.velocity[c](2), -3e-3, 1e-12);
            ++checked;
        }
    EXPECT_GT(checked, 50);
    EXPECT_NEAR(meanN/checked, 1.0, 0.01);
    std::printf("uniform lattice: mean n / n0 = %.5f over %d cells\n",
                meanN/checked, checked);
    // the material comes from the particle table
    EXPECT_NEAR(res.material.d, 2*R, 1e-15);
    EXPECT_NEAR(res.material.rho, rhoP, 1e-9);
    EXPECT_DOUBLE_EQ(res.wedgeAngle, wedge);
}


TEST(CoarseGraining, KernelConservesMass)
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> ur(0.03, 0.05), uphi(0, wedge),
        uz(0.01, 0.02);
    for (KernelType t : {KernelType::gaussian, KernelType::lucy})
    {
        synthetic::Run run = baseRun();
        synthetic::Frame fr;
        double M = 0;
        for (int i = 0; i < 300; ++i)
        {
            run.addParticle(1e-3, 2500);
            M += run.mass.back();
            fr.position.push_back(cart(ur(gen), uphi(gen), uz(gen)));
            fr.velocity.push_back({0, 0, 0});
        }
        run.frames.push_back(fr);
        const std::string file = synthetic::tempName("mass");
        synthetic::write(run, file);
        CgSettings s = settingsFor(0.02, 0.06, 0.0, 0.03, 160, 120, 1e-3);
        s.kernel = t;
        const CgResult res = coarseGrain(SnapshotFile(file), s);
        const double dr = 0.04/160, dz = 0.03/120;
        double sum = 0;
        for (std::size_t iz = 0; iz < res.nz; ++iz)
            for (std::size_t ir = 0; ir < res.nr; ++ir)
                sum += res.density[res.index(iz, ir)]*wedge*res.r[ir]*dr*dz;
        EXPECT_NEAR(sum/M, 1.0, 1e-4) << kernelTypeName(t);
        std::printf("mass conservation (%s): sum rho dV / M - 1 = %.2e\n",
                    kernelTypeName(t).c_str(), sum/M - 1);
    }
}


TEST(CoarseGraining, StressOfOneKnownContact)
{
    // two particles on a radial line at phi = 15 deg, repulsive force F
    const double phi = wedge/2, r0 = 0.05, z0 = 0.015, R = 1e-3;
    const double delta = 0.99e-3, F = 0.02;     // half-distance, force [N]
    synthetic::Run run = baseRun();
    synthetic::Frame fr;
    run.addParticle(R, 2000);
    run.addParticle(R, 2000);
    fr.position = {cart(r0 + delta, phi, z0), cart(r0 - delta, phi, z0)};
    fr.velocity = {{0, 0, 0}, {0, 0, 0}};
    const Vec er = {std::cos(phi), std::sin(phi), 0};
    synthetic::Contact c;
    c.i = 0; c.j = 1;
    c.force = {F*er[0], F*er[1], 0};
    c.branch = {2*delta*er[0], 2*delta*er[1], 0};
    c.point = cart(r0, phi, z0);
    fr.contacts.push_back(c);
    run.frames.push_back(fr);
    const std::string file = synthetic::tempName("contact");
    synthetic::write(run, file);

    const double w = 1e-3;
    const CgResult res = coarseGrain(SnapshotFile(file),
        settingsFor(0.04, 0.06, 0.005, 0.025, 80, 80, w));

    // hand computation: sigma_rr(r, z) = F 2 delta int_0^1 psi(r - r_s, z - z0)
    // / (Phi r_s) ds, r_s = r0 + delta - 2 delta s; all other components 0
    double virial = 0, maxErr = 0, peak = 0;
    const double dr = 0.02/80, dz = 0.02/80;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const double r = res.r[ir], z = res.z[iz];
            double hand = 0;
            const int ns = 2000;
            for (int k = 0; k < ns; ++k)
            {
                const double rs = r0 + delta - 2*delta*(k + 0.5)/ns;
                hand += gauss2(r - rs, z - z0, w)/(wedge*rs)/ns;
            }
            hand *= F*2*delta;
            const Eigen::Matrix3d& s = res.stressContact[res.index(iz, ir)];
            maxErr = std::max(maxErr, std::abs(s(0, 0) - hand));
            peak = std::max(peak, hand);
            EXPECT_NEAR(s(1, 1), 0, 1e-9*peak + 1e-12);
            EXPECT_NEAR(s(2, 2), 0, 1e-12);
            EXPECT_NEAR(s(0, 2), 0, 1e-12);
            virial += s(0, 0)*wedge*r*dr*dz;
        }
    EXPECT_GT(peak, 0);
    EXPECT_LT(maxErr/peak, 2e-3);
    // the volume integral of the contact stress is f . b
    EXPECT_NEAR(virial/(F*2*delta), 1.0, 1e-3);
    std::printf("one contact: max |sigma_rr - hand| / peak = %.2e, "
                "int sigma_rr dV / (f b) - 1 = %.2e\n", maxErr/peak,
                virial/(F*2*delta) - 1);
    // pressure is positive (compressive) at the contact
    const std::size_t ir = static_cast<std::size_t>((r0 - 0.04)/dr);
    const std::size_t iz = static_cast<std::size_t>((z0 - 0.005)/dz);
    EXPECT_GT(res.stress[res.index(iz, ir)].trace(), 0);
}


TEST(CoarseGraining, WallContactIsIncluded)
{
    // one particle resting on the bottom wall (wall 0, j = -1)
    const double R = 1e-3, delta = 1e-5, F = 0.01, r0 = 0.05;
    synthetic::Run run = baseRun();
    synthetic::Frame fr;
    run.addParticle(R, 2000);
    fr.position = {cart(r0, wedge/2, R - delta)};
    fr.velocity = {{0, 0, 0}};
    synthetic::Contact c;
    c.i = 0; c.j = -1;
    c.force = {0, 0, F};
    c.branch = {0, 0, R - delta};
    c.point = cart(r0, wedge/2, 0);
    fr.contacts.push_back(c);
    run.frames.push_back(fr);
    const std::string file = synthetic::tempName("wall");
    synthetic::write(run, file);
    const CgResult res = coarseGrain(SnapshotFile(file),
        settingsFor(0.04, 0.06, -0.005, 0.008, 80, 52, 1e-3));
    double virial = 0;
    const double dr = 0.02/80, dz = 0.013/52;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
        for (std::size_t ir = 0; ir < res.nr; ++ir)
            virial += res.stressContact[res.index(iz, ir)](2, 2)
                    *wedge*res.r[ir]*dr*dz;
    EXPECT_NEAR(virial/(F*(R - delta)), 1.0, 1e-3);
    std::printf("wall contact: int sigma_zz dV / (f b) - 1 = %.2e\n",
                virial/(F*(R - delta)) - 1);
}


TEST(CoarseGraining, StaticBedHydrostaticPressure)
{
    // a full ring (Phi = 2 pi) of a touching simple-cubic lattice, L layers,
    // contact forces from hydrostatics: vertical contacts carry the weight
    // above, horizontal ones the same load (isotropic stress), the bottom
    // layer rests on the wall. p must be rho_b g (H - z), rho_b = m / a^3.
    const double R = 1.1e-3, a = 2*R, rhoP = 2000, g = 9.81;
    const double r0 = 0.02, r1 = 0.04;
    const int L = 12;
    const double m = rhoP*4.0/3.0*pi*R*R*R;
    synthetic::Run run = baseRun();
    run.parameters.erase("wedgeAngle");     // estimated: a full ring
    synthetic::Frame fr;
    std::map<std::array<int, 3>, int> at;
    const int nx = static_cast<int>(r1/a) + 1;
    for (int k = 0; k < L; ++k)
        for (int ix = -nx; ix <= nx; ++ix)
            for (int iy = -nx; iy <= nx; ++iy)
            {
                const double x = (ix + 0.5)*a, y = (iy + 0.5)*a;
                const double r = std::hypot(x, y);
                if (r < r0 || r > r1) continue;
                at[{ix, iy, k}] = static_cast<int>(run.radius.size());
                run.addParticle(R, rhoP);
                fr.position.push_back({x, y, R + k*a});
                fr.velocity.push_back({0, 0, 0});
            }
    for (const auto& kv : at)
    {
        const int ix = kv.first[0], iy = kv.first[1], k = kv.first[2];
        const int i = kv.second;
        const double load = (L - k - 0.5)*m*g;   // isotropic at this layer
        const Vec& xi = fr.position[static_cast<std::size_t>(i)];
        // neighbour above: i is below, force on i from above points down
        auto up = at.find({ix, iy, k + 1});
        if (up != at.end())
        {
            synthetic::Contact c;
            c.i = i; c.j = up->second;
            c.force = {0, 0, -(L - k - 1)*m*g};
            c.branch = {0, 0, -a};
            c.point = {xi[0], xi[1], xi[2] + R};
            fr.contacts.push_back(c);
        }
        for (int dir = 0; dir < 2; ++dir)
        {
            auto nb = at.find({ix + (dir == 0), iy + (dir == 1), k});
            if (nb == at.end()) continue;
            synthetic::Contact c;
            c.i = i; c.j = nb->second;
            // j lies at +a along x or y: b = x_i - x_j = -a e, repulsive
            // force on i points from j to i, i.e. along -e
            c.force = {dir == 0 ? -load : 0, dir == 1 ? -load : 0, 0};
            c.branch = {dir == 0 ? -a : 0, dir == 1 ? -a : 0, 0};
            c.point = {xi[0] + (dir == 0)*R, xi[1] + (dir == 1)*R, xi[2]};
            fr.contacts.push_back(c);
        }
        if (k == 0)
        {
            synthetic::Contact c;
            c.i = i; c.j = -1;
            c.force = {0, 0, L*m*g};
            c.branch = {0, 0, R};
            c.point = {xi[0], xi[1], 0};
            fr.contacts.push_back(c);
        }
    }
    run.frames.push_back(fr);
    const std::string file = synthetic::tempName("bed");
    synthetic::write(run, file);

    CgSettings s = settingsFor(r0, r1, 0.0, L*a, 20, 24, a);
    const CgResult res = coarseGrain(SnapshotFile(file), s);
    EXPECT_NEAR(res.wedgeAngle, 2*pi, 1e-12);
    const double rhoB = m/(a*a*a), H = L*a;
    int checked = 0;
    double worst = 0;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const double r = res.r[ir], z = res.z[iz];
            if (r < r0 + 3*a || r > r1 - 3*a || z < 3*a || z > H - 3*a)
                continue;
            const std::size_t c = res.index(iz, ir);
            const double hydro = rhoB*g*(H - z);
            worst = std::max(worst, std::abs(res.p[c]/hydro - 1));
            EXPECT_NEAR(res.p[c]/hydro, 1.0, 0.03) << "r " << r << " z " << z;
            EXPECT_NEAR(res.density[c]/rhoB, 1.0, 0.03);
            EXPECT_LT(res.tau[c]/res.p[c], 0.05);   // isotropic: no shear
            ++checked;
        }
    EXPECT_GT(checked, 20);
    std::printf("static bed: worst |p/p_hydro - 1| = %.4f over %d cells\n",
                worst, checked);
}


TEST(CoarseGraining, RigidRotationHasNoShearRate)
{
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> ur(0.03, 0.09), uphi(0, wedge),
        uz(0.0, 0.03);
    synthetic::Run run = baseRun();
    const double Omega = 2*pi*0.01;   // rad/s
    synthetic::Frame fr;
    for (int i = 0; i < 3000; ++i)
    {
        run.addParticle(1.1e-3, 2000);
        const double r = ur(gen), phi = uphi(gen);
        fr.position.push_back(cart(r, phi, uz(gen)));
        fr.velocity.push_back(cylVel(phi, 0, Omega*r, 0));
    }
    run.frames.push_back(fr);
    const std::string file = synthetic::tempName("rigid");
    synthetic::write(run, file);
    const CgResult res = coarseGrain(SnapshotFile(file),
        settingsFor(0.03, 0.09, 0.0, 0.03, 47, 47, 1.1e-3));
    int checked = 0;
    for (std::size_t c = 0; c < res.gammaDot.size(); ++c)
    {
        if (std::isnan(res.gammaDot[c]) || res.density[c] <= 0) continue;
        EXPECT_NEAR(res.angularVelocity[c], Omega, 1e-12*Omega);
        EXPECT_LT(res.gammaDot[c], 1e-10*Omega);
        ++checked;
    }
    EXPECT_GT(checked, 1000);
}


TEST(CoarseGraining, DifferentialRotationShearRate)
{
    // omega_i = w0 + b (r_i - rc) + e z_i on a lattice: the paper's
    // gammaDot = 1/2 sqrt((du/dr - u/r)^2 + (du/dz)^2) = r/2 sqrt(b^2 + e^2)
    const double a = 2e-3;
    synthetic::Run run = baseRun();
    synthetic::Frame fr;
    lattice(run, fr, a, 0.9e-3, 0.03, 0.09, 0.0, 0.03, 2000);
    const double w0 = 0.05, b = 2.0, e = 0.7, rc = 0.06;
    for (std::size_t i = 0; i < fr.position.size(); ++i)
    {
        const double x = fr.position[i][0], y = fr.position[i][1];
        const double r = std::hypot(x, y), phi = std::atan2(y, x);
        const double om = w0 + b*(r - rc) + e*fr.position[i][2];
        fr.velocity[i] = cylVel(phi, 0, om*r, 0);
    }
    run.frames.push_back(fr);
    const std::string file = synthetic::tempName("shear");
    synthetic::write(run, file);
    CgSettings s = settingsFor(0.03, 0.09, 0.0, 0.03, 30, 15, 2e-3);
    s.kernel = KernelType::lucy;
    s.cutoff = 8e-3;
    const CgResult res = coarseGrain(SnapshotFile(file), s);
    int checked = 0;
    double worst = 0;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const double r = res.r[ir], z = res.z[iz];
            if (r < 0.04 || r > 0.08 || z < 0.008 || z > 0.022) continue;
            const std::size_t c = res.index(iz, ir);
            const double ratio = res.gammaDot[c]/(0.5*r*std::hypot(b, e));
            worst = std::max(worst, std::abs(ratio - 1));
            EXPECT_NEAR(ratio, 1.0, 0.02);
            EXPECT_NEAR(res.angularVelocity[c], w0 + b*(r - rc) + e*z,
                        0.002*w0);
            ++checked;
        }
    EXPECT_GT(checked, 50);
    std::printf("differential rotation: worst |gammaDot/exact - 1| = %.4f "
                "over %d cells\n", worst, checked);
}


TEST(CoarseGraining, OutputRoundTripAndBadInput)
{
    synthetic::Run run = baseRun();
    synthetic::Frame fr;
    lattice(run, fr, 2e-3, 0.9e-3, 0.03, 0.05, 0.0, 0.01, 2000);
    fr.time = 1.0;
    run.frames.push_back(fr);
    fr.time = 2.0;
    run.frames.push_back(fr);
    const std::string file = synthetic::tempName("io");
    synthetic::write(run, file);
    CgSettings s = settingsFor(0.03, 0.05, 0.0, 0.01, 10, 5, 2e-3);
    s.tStart = 1.5;
    const CgResult res = coarseGrain(SnapshotFile(file), s);
    EXPECT_EQ(res.nSnapshots, 1u);
    writeCgH5(res, "synthetic_io_cg.h5");
    const CgResult back = readCgH5("synthetic_io_cg.h5");
    ASSERT_EQ(back.density.size(), res.density.size());
    for (std::size_t c = 0; c < res.density.size(); ++c)
    {
        EXPECT_DOUBLE_EQ(back.density[c], res.density[c]);
        EXPECT_DOUBLE_EQ(back.stress[c](0, 1), res.stress[c](0, 1));
    }
    EXPECT_DOUBLE_EQ(back.material.k, 120.0);

    s.tStart = 5;
    s.tEnd = 6;
    try
    {
        coarseGrain(SnapshotFile(file), s);
        FAIL() << "expected an error for an empty window";
    }
    catch (const std::runtime_error& e)
    {
        EXPECT_NE(std::string(e.what()).find("no snapshot in the time window"),
                  std::string::npos) << e.what();
    }
    s.tStart = 0;
    s.nr = 1;
    EXPECT_THROW(coarseGrain(SnapshotFile(file), s), std::invalid_argument);
    EXPECT_THROW(SnapshotFile("no_such_file.h5"), std::runtime_error);
}


TEST(CoarseGraining, TimeSlicesResampleExactly)
{
    // six frames of a differentially rotating lattice with one contact whose
    // force changes per frame, kept as three slices of two frames: all
    // slices once give the full coarse-graining; slice 0 twice gives the
    // coarse-graining of its two frames alone (a window cut there)
    const double a = 2e-3;
    synthetic::Run run = baseRun();
    synthetic::Frame fr;
    lattice(run, fr, a, 0.9e-3, 0.03, 0.09, 0.0, 0.03, 2000);
    const double phi = wedge/2, r0 = 0.06, z0 = 0.015, delta = 0.99e-3;
    const std::size_t nLattice = fr.position.size();
    run.addParticle(1e-3, 2000);
    run.addParticle(1e-3, 2000);
    const Vec er = {std::cos(phi), std::sin(phi), 0};
    for (int f = 0; f < 6; ++f)
    {
        synthetic::Frame k = fr;
        k.time = 0.1*f;
        k.position.push_back(cart(r0 + delta, phi, z0));
        k.position.push_back(cart(r0 - delta, phi, z0));
        k.velocity.resize(nLattice + 2, {0, 0, 0});
        const double b = 1.0 + 0.3*f;       // the shear rate varies in time
        for (std::size_t i = 0; i < nLattice; ++i)
        {
            const double x = k.position[i][0], y = k.position[i][1];
            const double r = std::hypot(x, y), ph = std::atan2(y, x);
            k.velocity[i] = cylVel(ph, 0, (0.05 + b*(r - 0.06))*r, 0);
        }
        const double F = 0.02*(1 + 0.5*f);
        synthetic::Contact c;
        c.i = int(nLattice); c.j = int(nLattice) + 1;
        c.force = {F*er[0], F*er[1], 0.3*F};
        c.branch = {2*delta*er[0], 2*delta*er[1], 0};
        c.point = cart(r0, phi, z0);
        k.contacts.push_back(c);
        run.frames.push_back(k);
    }
    const std::string file = synthetic::tempName("slices");
    synthetic::write(run, file);
    CgSettings s = settingsFor(0.03, 0.09, 0.0, 0.03, 24, 12, 2e-3);
    s.maxTimeSlices = 3;
    const CgResult res = coarseGrain(SnapshotFile(file), s);
    ASSERT_EQ(res.slices.nSlices, 3u);
    EXPECT_EQ(res.slices.nSnapshots, (std::vector<double>{2, 2, 2}));
    EXPECT_DOUBLE_EQ(res.slices.tFirst[1], 0.2);
    EXPECT_DOUBLE_EQ(res.slices.tLast[1], 0.3);

    auto relDiff = [](const CgResult& x, const CgResult& y)
    {
        double worst = 0, scaleS = 0, scaleG = 0;
        for (std::size_t c = 0; c < x.stress.size(); ++c)
        {
            scaleS = std::max(scaleS, x.stress[c].norm());
            scaleG = std::max(scaleG, std::abs(x.dOmegaDr[c]));
        }
        for (std::size_t c = 0; c < x.stress.size(); ++c)
        {
            // deriveRheology uses the symmetric part (the slices keep it)
            const Eigen::Matrix3d d = x.stress[c] - y.stress[c];
            worst = std::max(worst, 0.5*(d + d.transpose()).norm()/scaleS);
            worst = std::max(worst, std::abs(x.dOmegaDr[c] - y.dOmegaDr[c])
                                    /scaleG);
            worst = std::max(worst, std::abs(x.solidFraction[c]
                                             - y.solidFraction[c]));
        }
        return worst;
    };
    // the slices carry the sums in double until written: exact to rounding
    const CgResult all = resampleInTime(res, {1, 1, 1});
    EXPECT_LT(relDiff(res, all), 1e-12);
    EXPECT_EQ(all.nSnapshots, 6u);
    CgSettings first = s;
    first.tEnd = 0.15;
    const CgResult direct = coarseGrain(SnapshotFile(file), first);
    ASSERT_EQ(direct.nSnapshots, 2u) << direct.tFirst << " " << direct.tLast;
    const CgResult twice = resampleInTime(res, {2, 0, 0});
    EXPECT_LT(relDiff(direct, twice), 1e-12);
    EXPECT_GT(relDiff(res, twice), 0.05);     // the slices do differ
    // written as 32-bit floats: equal to float precision after a round trip
    const std::string h5 = synthetic::tempName("slices_cg");
    writeCgH5(res, h5);
    const CgResult back = readCgH5(h5);
    ASSERT_EQ(back.slices.nSlices, 3u);
    EXPECT_LT(relDiff(res, resampleInTime(back, {1, 1, 1})), 1e-6);
    // bad weights
    EXPECT_THROW(resampleInTime(res, {1, 1}), std::invalid_argument);
    EXPECT_THROW(resampleInTime(res, {0, 0, 0}), std::invalid_argument);
    EXPECT_THROW(resampleInTime(res, {1, -1, 1}), std::invalid_argument);
    CgResult none = res;
    none.slices = CgTimeSlices();
    try
    {
        resampleInTime(none, {});
        ADD_FAILURE() << "no throw";
    }
    catch (const std::invalid_argument& e)
    {
        EXPECT_NE(std::string(e.what()).find("no time slices"),
                  std::string::npos) << e.what();
    }
    // the decorrelation of three slices is not defined (fewer than 4)
    EXPECT_EQ(decorrelationTime(res).tauSlices(), 0);
}
