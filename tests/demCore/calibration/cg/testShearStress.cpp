// The shear stress of mu (issue 13, item 5): beside tau = sqrt(s:s/2) the
// coarse-graining gives the stress on the flow's shear planes,
// tau_sp = sqrt(sigma_rphi^2 + sigma_zphi^2) of sym(sigma), basis (r, phi, z).
// Hand computations on a stress with normal-stress differences; the setting
// switches which one mu and eta* use; unknown values are refused naming the
// option or key, the value and the allowed values; cg.h5 keeps both.
#include "campaign/campaign.hpp"
#include "io/cgOutput.hpp"
#include "cg/coarseGraining.hpp"

#include <gtest/gtest.h>

#include <hdf5.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace demcore::calibration;
namespace rh = granular::rheology;
namespace fs = std::filesystem;

namespace
{

// Cell 0 (r = 0.05 m): p = 1000 Pa, normal-stress differences, a non-
// symmetric rphi pair and a sigma_rz:
//   sigma_rr = 1060, sigma_phiphi = 980, sigma_zz = 960        (p = 1000)
//   sigma_rphi = 34, sigma_phir = 26   -> sym 30
//   sigma_zphi = sigma_phiz = 40,  sigma_rz = sigma_zr = 12
// By hand: tau_sp = sqrt(30^2 + 40^2) = 50;
//   s = diag(60, -20, -40) + offdiagonal (30, 40, 12):
//   s:s = 60^2 + 20^2 + 40^2 + 2 (30^2 + 40^2 + 12^2) = 10888,
//   tau = sqrt(10888/2) = sqrt(5444) = 73.78...
// Cell 1 (r = 0.07 m): isotropic p = 500 Pa plus sigma_rphi = sigma_phir =
// 20 only (the stress of a Newtonian continuum in this flow): tau = tau_sp
// = 20.
// Both cells have the same |grad omega|, so gammaDot = r/2 |grad omega| of
// cell 0 is 5/7 of cell 1's: cell 1 is the band centre (> 0.8 max), cell 0
// lies outside it (but is included).
const double tauDev0 = std::sqrt(5444.0);

CgResult twoCells(ShearStress which)
{
    CgResult res;
    res.nr = 2;
    res.nz = 1;
    res.r = {0.05, 0.07};
    res.z = {0.02};
    res.material = rh::MaterialProperties::paper(0.0);
    res.settings.shearStress = which;
    res.settings.excludeRBelow = 0.04;
    res.settings.excludeRAbove = 0.08;
    res.settings.excludeZBelow = 0.01;
    res.settings.excludeZAbove = 0.03;
    res.numberDensity = {1e8, 1e8};
    res.density = {1200, 1200};
    res.solidFraction = {0.6, 0.6};
    res.velocity.assign(2, Eigen::Vector3d::Zero());
    res.angularVelocity = {0.01, 0.02};
    res.dOmegaDr = {3.0, 3.0};
    res.dOmegaDz = {4.0, 4.0};
    Eigen::Matrix3d s0;
    s0 << 1060, 34, 12,
          26, 980, 40,
          12, 40, 960;
    Eigen::Matrix3d s1 = 500*Eigen::Matrix3d::Identity();
    s1(0, 1) = s1(1, 0) = 20;
    res.stress = {s0, s1};
    res.stressContact = res.stress;
    res.stressKinetic.assign(2, Eigen::Matrix3d::Zero());
    deriveRheology(res);
    return res;
}

double etaStarOf(const CgResult& res, std::size_t c, double tau)
{
    const rh::ShearRate rate =
        rh::ShearRate::fromPaperDefinition(res.gammaDot[c]);
    return rh::dimensionlessViscosity(rh::apparentViscosity(tau, rate),
                                      res.material);
}

} // namespace


TEST(ShearStress, HandComputedStressOnTheShearPlanes)
{
    EXPECT_DOUBLE_EQ(shearPlaneStress(twoCells(ShearStress::deviatoric)
                                      .stress[0]), 50.0);
    for (ShearStress which : {ShearStress::deviatoric, ShearStress::shearPlanes})
    {
        const CgResult res = twoCells(which);
        SCOPED_TRACE(shearStressName(which));
        EXPECT_DOUBLE_EQ(res.p[0], 1000.0);
        EXPECT_DOUBLE_EQ(res.tauShearPlanes[0], 50.0);
        EXPECT_NEAR(res.tau[0], tauDev0, 1e-12);
        EXPECT_GT(res.tau[0] - res.tauShearPlanes[0], 23.0);
        EXPECT_DOUBLE_EQ(res.muShearPlanes[0], 0.05);
        // no normal-stress differences: both definitions agree
        EXPECT_DOUBLE_EQ(res.tauShearPlanes[1], 20.0);
        EXPECT_NEAR(res.tau[1], 20.0, 1e-12);
        EXPECT_DOUBLE_EQ(res.muShearPlanes[1], 0.04);
        EXPECT_EQ(res.bandCentre[0], 0);
        EXPECT_EQ(res.included[0], 1);
        EXPECT_EQ(res.bandCentre[1], 1);
    }
}


TEST(ShearStress, TheSettingSwitchesWhichTauMuAndEtaStarUse)
{
    EXPECT_EQ(CgSettings().shearStress, ShearStress::shearPlanes);

    const CgResult sp = twoCells(ShearStress::shearPlanes);
    EXPECT_DOUBLE_EQ(sp.mu[0], 0.05);
    EXPECT_DOUBLE_EQ(sp.mu[1], 0.04);
    EXPECT_DOUBLE_EQ(sp.etaStar[0], etaStarOf(sp, 0, 50.0));

    const CgResult dev = twoCells(ShearStress::deviatoric);
    EXPECT_NEAR(dev.mu[0], tauDev0/1000, 1e-15);
    EXPECT_NEAR(dev.mu[1], 0.04, 1e-15);
    EXPECT_NEAR(dev.etaStar[0], etaStarOf(dev, 0, tauDev0),
                1e-12*dev.etaStar[0]);
    EXPECT_GT(dev.etaStar[0], 1.4*sp.etaStar[0]);

    // the comparison: outside the band centre (cell 0) the difference of
    // the hand values, at the centre (cell 1) none
    const ShearStressComparison c = compareShearStresses(sp);
    EXPECT_EQ(c.centre.n, 1u);
    EXPECT_NEAR(c.centre.mean, 0.0, 1e-15);
    EXPECT_EQ(c.outside.n, 1u);
    EXPECT_NEAR(c.outside.mean, tauDev0/1000 - 0.05, 1e-15);
    EXPECT_NEAR(c.outside.spread, 0.0, 1e-12);
    EXPECT_NEAR(c.outside.meanDeviatoric, tauDev0/1000, 1e-15);
    EXPECT_DOUBLE_EQ(c.outside.meanShearPlanes, 0.05);
    const std::string line = describeShearStresses(sp);
    EXPECT_NE(line.find("mu uses the shearPlanes shear stress"),
              std::string::npos) << line;
    EXPECT_NE(line.find("band centre 0 +- 0"), std::string::npos) << line;
}


TEST(ShearStress, UnknownValuesAreRefusedNamingOptionValueAndAllowed)
{
    EXPECT_EQ(shearStressFromName("deviatoric"), ShearStress::deviatoric);
    EXPECT_EQ(shearStressFromName("shearPlanes"), ShearStress::shearPlanes);
    for (ShearStress s : {ShearStress::deviatoric, ShearStress::shearPlanes})
    {
        EXPECT_EQ(shearStressFromName(shearStressName(s)), s);
    }
    try
    {
        shearStressFromName("J2", "--shear-stress");
        FAIL() << "expected an error";
    }
    catch (const std::invalid_argument& e)
    {
        EXPECT_STREQ(e.what(), "--shear-stress = 'J2' is not known: allowed "
                               "deviatoric, shearPlanes");
    }

    // the cg command: exit status and message
    const std::string cmd = std::string(DEMCORE_CALIBRATE_EXE)
        + " cg no/such/run --shear-stress J2 2>&1";
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::array<char, 4096> buf;
    for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;)
    {
        out.append(buf.data(), n);
    }
    EXPECT_NE(pclose(p), 0) << out;
    EXPECT_NE(out.find("--shear-stress = 'J2' is not known: allowed "
                       "deviatoric, shearPlanes"), std::string::npos) << out;

    // a campaign's [cg] key: file, key, value, allowed values
    fs::create_directories("shearStressCampaign");
    std::ofstream("shearStressCampaign/base.toml") << "\n";
    auto campaign = [](const std::string& cg)
    {
        std::ofstream("shearStressCampaign/c.toml")
            << "[campaign]\nbase = \"base.toml\"\n[cg]\n" << cg
            << "\n[[runs]]\nname = \"dry\"\n";
        return loadCampaign("shearStressCampaign/c.toml");
    };
    EXPECT_EQ(campaign("shearStress = \"deviatoric\"").cg.shearStress,
              ShearStress::deviatoric);
    EXPECT_EQ(campaign("shearStress = \"shearPlanes\"").cg.shearStress,
              ShearStress::shearPlanes);
    EXPECT_EQ(campaign("").cg.shearStress, CgSettings().shearStress);
    for (const char* bad : {"shearStress = \"tau\"", "shearStress = 1"})
    {
        try
        {
            campaign(bad);
            FAIL() << "expected an error for " << bad;
        }
        catch (const std::runtime_error& e)
        {
            const std::string m = e.what();
            EXPECT_NE(m.find("campaign file 'shearStressCampaign/c.toml'"),
                      std::string::npos) << m;
            EXPECT_NE(m.find("[cg] key 'shearStress'"), std::string::npos)
                << m;
            EXPECT_NE(m.find("allowed deviatoric, shearPlanes"),
                      std::string::npos) << m;
            EXPECT_NE(m.find(std::string(bad).find("tau") != std::string::npos
                             ? "= 'tau' is not known" : "= 1 is not a string"),
                      std::string::npos) << m;
        }
    }
}


TEST(ShearStress, CgFileKeepsBothAndReadsOlderFiles)
{
    const CgResult res = twoCells(ShearStress::deviatoric);
    writeCgH5(res, "shearStress_cg.h5");
    writeCgCsv(res, "shearStress_cg.csv");
    const CgResult back = readCgH5("shearStress_cg.h5");
    EXPECT_EQ(back.settings.shearStress, ShearStress::deviatoric);
    ASSERT_EQ(back.tauShearPlanes.size(), 2u);
    EXPECT_DOUBLE_EQ(back.tauShearPlanes[0], 50.0);
    EXPECT_DOUBLE_EQ(back.muShearPlanes[0], 0.05);
    EXPECT_DOUBLE_EQ(back.mu[0], res.mu[0]);
    {
        std::ifstream csv("shearStress_cg.csv");
        std::string header;
        std::getline(csv, header);
        EXPECT_NE(header.find(",tauShearPlanes,muShearPlanes"),
                  std::string::npos) << header;
    }

    // a file of the first version: no shearStress attribute, no datasets;
    // mu then was sqrt(s:s/2)/p, and tau_sp comes from /fields/stress
    hid_t f = H5Fopen("shearStress_cg.h5", H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5Ldelete(f, "/derived/tauShearPlanes", H5P_DEFAULT);
    H5Ldelete(f, "/derived/muShearPlanes", H5P_DEFAULT);
    H5Adelete_by_name(f, "/analysis", "shearStress", H5P_DEFAULT);
    H5Fclose(f);
    const CgResult old = readCgH5("shearStress_cg.h5");
    EXPECT_EQ(old.settings.shearStress, ShearStress::deviatoric);
    ASSERT_EQ(old.tauShearPlanes.size(), 2u);
    EXPECT_DOUBLE_EQ(old.tauShearPlanes[0], 50.0);
    EXPECT_DOUBLE_EQ(old.muShearPlanes[1], 0.04);
}
