// demCore calibration: campaigns (demCore calibrate CAMPAIGN).
//
// A campaign file (TOML, demCore/cases/quick.toml, paper.toml) names an
// engine configuration (the base) and a list of runs, each a set of
// overrides of the base's keys ("section.key" = value). calibrate
//   1. writes every run's configuration, CAMPAIGN_DIR/configs/<run>.toml;
//   2. prepares one settled packing from the base (demCore prepare) that
//      every run starts from (sharedPacking = true), unless present; runs
//      that change a key of the engine's packing identity (geometry except
//      rotationRate, particles, physics, preparation, run.seed) prepare
//      their own;
//   3. runs `demCore run <config> -d <run dir>` for every run, each its own
//      process, `jobs` at a time (default: cores / threadsPerRun), output in
//      <run dir>/log.calibrate; a run that finished (the engine's marker
//      <run dir>/done, config unchanged) is not redone, an interrupted one resumes
//      from its checkpoint (the engine's own resume), a changed config
//      starts fresh;
//   4. coarse-grains every run ([cg] settings) and fits them all ([fit]:
//      sequential stages, joint fit, block-bootstrap errors; with replicas
//      also each replica alone, for the spread between realizations),
//      writing CAMPAIGN_DIR/fit/ (granularCoefficients, fit.h5, CSV, PNG),
//      and prints each run's Bo_g next to the paper's Eq. (Bol) value.
// --dry-run writes the configurations and prints one command per step
// (packing, each run, cg, fit), so a scheduler can spread them; --emit
// slurm DIR writes them as Slurm jobs instead (slurmScript.hpp).
#pragma once

#include "cg/coarseGraining.hpp"
#include "fit/rheologyFit.hpp"

#include <toml.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace demcore
{
namespace calibration
{

struct CampaignRun
{
    std::string name;
    std::vector<std::pair<std::string, toml::value>> overrides;
    std::string dir;
    std::string config;
    std::size_t replica = 0;     //!< 0 .. replicas-1
    std::int64_t seed = 1;       //!< run.seed of its packing
};

struct Campaign
{
    std::string file;
    std::string base;            //!< absolute
    std::string output;          //!< campaign folder, absolute
    int threadsPerRun = 1;
    int jobs = 0;                //!< 0: cores / threadsPerRun
    bool sharedPacking = true;
    std::string description;
    double estimatedWallHours = 0;   //!< documented estimate (0: none)
    CgSettings cg;
    FitSettings fit;
    std::vector<CampaignRun> runs;
    //- Independent realizations: every run repeated from `replicas`
    //  packings, replica k with run.seed = seed + k (runs named
    //  <name>_r<k> for k > 0, packings packing_r<k>.h5)
    std::size_t replicas = 1;
    std::int64_t seed = 1;       //!< the base's run.seed, or --seed
    bool seedOverridden = false;
    std::vector<std::int64_t> replicaSeeds() const;
};

//- Read and check a campaign file; output folder: outputOverride if not
//  empty, else [campaign] output relative to the working directory
Campaign loadCampaign
(
    const std::string& path,
    const std::string& outputOverride = std::string(),
    const std::int64_t* seedOverride = nullptr
);

struct CalibrateOptions
{
    bool dryRun = false;
    int jobs = 0;                //!< overrides the campaign's when > 0
    std::string demCore;         //!< the engine's executable
    bool noPlots = false;
    std::string emitKind;        //!< --emit KIND DIR: write job scripts
    std::string emitDir;         //!<   instead of running (slurmScript.hpp)
};

//- One word for a POSIX shell: always single-quoted ('\'' for a quote
//  inside)
std::string shellWord(const std::string& s);

//- The shared packing of a replica: CAMPAIGN/packing.h5 for replica 0,
//  CAMPAIGN/packing_r<k>.h5 for replica k
std::string packingPath(const Campaign& c, std::size_t replica);

//- The configuration that prepares it: the base for replica 0 at the
//  base's seed, else CAMPAIGN/configs/packing_r<k>.toml (the base with
//  run.seed = seed + k), written when missing or changed
std::string packingConfig(const Campaign& c, std::size_t replica);

//- The whole campaign; returns 0 when every stage succeeded
int calibrate(const Campaign& c, const CalibrateOptions& o);

} // namespace calibration
} // namespace demcore
