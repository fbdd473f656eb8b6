// demCore calibration: where a run's steady state begins (issue 13, item 6).
//
// Two series per snapshot: the torque about the axis that the grains exert
// on the driving (moving fixed, kind 2) particles, from the snapshot's
// contacts, and the kinetic energy of the free particles. CHOICE: a series
// is steady from the start of the first block of b = max(2, ceil(2 tau))
// snapshots after which every block mean lies within 4 s sqrt(tau / b) of
// the plateau mean m (4: 100 blocks of pure noise cross it by chance with
// a probability below 1 %). The plateau is the last third of the run: m
// its mean, s and tau the standard deviation and integrated autocorrelation
// time of the residuals of a straight line fitted to it; it must be flat,
// the line's slope below 3 of its standard errors. The run's steady start
// is the later of the two series' starts. Contacts with the smooth backing
// walls are left out of the torque (the rough layer of fixed particles
// shields them).
#pragma once

#include "io/snapshotFile.hpp"

#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

struct SteadyStateSeries
{
    std::vector<double> time, torque, kineticEnergy;
};

struct SteadyState
{
    bool found = false;
    double tStart = 0;               //!< the later of the two [s]
    double tTorque = 0, tKinetic = 0;
    std::string message;             //!< one line: both, or why none
};

//- The two series over every snapshot of the file
SteadyStateSeries steadyStateSeries(const SnapshotFile& file);

//- The plateau start of one series (see above); NaN and why when none
double plateauStart
(
    const std::vector<double>& time,
    const std::vector<double>& value,
    std::string& why
);

//- Both series of the file and the run's steady start
SteadyState detectSteadyState(const SnapshotFile& file);

} // namespace calibration
} // namespace demcore
