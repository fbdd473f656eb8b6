#pragma once
// Config: the run configuration (TOML, read with toml11). Every key is
// declared ONCE in configKeys() with its section, type, default (the
// paper's value), allowed range, unit and meaning; parsing, validation,
// the resolved TOML text, the HDF5 /parameters attributes and the README
// table (`demCore config --reference`) all loop over that table.
// An unknown section or key, a wrong type or a value out of range is a
// ConfigError naming the file, the key, the value and the allowed range.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace demcore
{

struct Parameters
{
    // [run]
    double duration = 200.0;
    double snapshotInterval = 0.5;
    double snapshotStart = 0.0;
    double checkpointInterval = 5.0;
    double timeStepFraction = 0.02;
    double timeStep = 0.0;
    double skin = 0.1;
    std::int64_t threads = 2;
    std::int64_t seed = 1;
    double logInterval = 10.0;
    double vtkInterval = 0.0;
    // [geometry]
    std::string geometry = "splitBottom";
    double innerRadius = 0.0147;
    double outerRadius = 0.110;
    double splitRadius = 0.085;
    double wedgeAngle = 30.0;
    double rotationRate = 0.01;
    double fillHeight = 0.040;
    std::string walls = "rough";
    double wallLayerThickness = 1.0;
    double wallFriction = 0.01;
    double boxLengthX = 0.05;
    double boxLengthY = 0.05;
    bool boxBottomWall = true;
    double columnLength = 0.08;
    double slabLength = 0.4;
    double slabDepth = 0.01;
    double siloWidth = 0.06;     //!< slot silo (issue 14): W_s
    double outletWidth = 0.014;  //!< slot silo: D
    double removalDepth = 3.0;   //!< slot silo: parking below this many mean diameters under the floor
    double inclination = 0.0;    //!< chute: the bed's angle to the horizontal [deg]
    // [particles]
    double meanDiameter = 2.2e-3;
    double diameterRatio = 0.5;
    double density = 2000.0;
    std::int64_t count = 0;
    // [physics]
    double gravity = 9.81;
    // [contact]
    double normalStiffness = 120.0;
    double normalDissipation = 0.5e-3;
    double friction = 0.01;
    double tangentialStiffness = 120.0;
    double tangentialDissipation = 0.5e-3;
    double rollingFriction = 0.0;
    double rollingStiffness = 120.0;
    double rollingDissipation = 0.5e-3;
    double torsionFriction = 0.0;
    double torsionStiffness = 120.0;
    double torsionDissipation = 0.5e-3;
    std::string adhesion = "none";
    // [liquidBridge]
    double surfaceTension = 0.0;
    double contactAngle = 20.0;
    double bridgeVolume = 75e-12;
    // [preparation]
    std::string packing = "";
    double packingFraction = 0.6;
    double settleEnergyRatio = 1e-5;
    double settleMaxTime = 3.0;
    double settleDissipation = 2e-2;

    std::string sourceFile = "(defaults)"; //!< not a key: where it was read

    //- d_min and d_max of the uniform diameter distribution
    double minDiameter() const { return 2.0*meanDiameter*diameterRatio/(1.0 + diameterRatio); }
    double maxDiameter() const { return 2.0*meanDiameter/(1.0 + diameterRatio); }
};

struct ConfigKey
{
    const char* section;
    const char* key;
    std::variant<double Parameters::*, std::int64_t Parameters::*, std::string Parameters::*,
                 bool Parameters::*> member;
    double min, max;      //!< numbers: allowed closed range [min, max] unless open
    bool minOpen, maxOpen;
    const char* choices;  //!< text keys: allowed values separated by '|' ("" = any)
    const char* unit;
    const char* meaning;
};

const std::vector<ConfigKey>& configKeys();

//- Read a TOML file (missing keys keep their defaults) and validate it
Parameters loadConfig(const std::string& path);
//- Parse TOML text; `name` is used in messages as the file name
Parameters parseConfig(const std::string& text, const std::string& name);
//- Checks across keys (R_i < R_s < R_o, the wedge divides 360, ...)
void validate(const Parameters& p);
//- The resolved configuration as TOML text (every key, in table order)
std::string toToml(const Parameters& p);
//- The key table as a Markdown table (README)
std::string configReference();
//- A number as the shortest text that reads back as the same double
std::string numberText(double v);
//- A value as text (for messages and attributes)
std::string valueText(const Parameters& p, const ConfigKey& k);

} // namespace demcore
