// demCore calibration: reader of the engine's snapshot file (snapshots.h5),
// layout version 1 as documented in demCore/docs/snapshot-layout.md. This is
// the ONLY way coarse-graining sees a run: no engine code is used.
#pragma once

#include "demcore/io/Hdf5File.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

//- Particle kinds of /particles/kind
enum class ParticleKind : std::int8_t
{
    free = 0,
    fixedAtRest = 1,
    fixedMoving = 2
};

struct ParticleTable
{
    std::vector<std::int64_t> id;
    std::vector<double> radius;
    std::vector<double> mass;
    std::vector<std::int8_t> kind;
    std::size_t size() const { return radius.size(); }
    bool isFree(std::size_t i) const
    {
        return kind[i] == static_cast<std::int8_t>(ParticleKind::free);
    }
};

struct Snapshot
{
    std::string name;
    double time = 0;
    std::int64_t step = 0;
    std::vector<Eigen::Vector3d> position;
    std::vector<Eigen::Vector3d> velocity;
    std::vector<Eigen::Vector3d> angularVelocity;

    // contacts
    std::vector<std::int32_t> contactI;
    std::vector<std::int32_t> contactJ;     //!< >= 0 particle, -1 - w wall w
    std::vector<Eigen::Vector3d> contactForce;  //!< on i from j
    std::vector<Eigen::Vector3d> contactBranch; //!< x_i - x_j' (or contact pt)
    std::vector<Eigen::Vector3d> contactPoint;
    std::vector<std::int8_t> contactBridge;
};

//- Name and time of one snapshot group
struct SnapshotEntry
{
    std::string name;
    double time;
};

class SnapshotFile
{
    H5File file_;
    ParticleTable particles_;
    std::vector<SnapshotEntry> entries_;   //!< sorted by time
    std::vector<std::string> walls_;

public:
    //- Open and check the layout attributes; throws with the file name
    explicit SnapshotFile(const std::string& path);

    const std::string& path() const { return file_.path(); }
    const ParticleTable& particles() const { return particles_; }
    const std::vector<SnapshotEntry>& entries() const { return entries_; }
    const std::vector<std::string>& walls() const { return walls_; }

    //- Entries with tStart <= time <= tEnd
    std::vector<SnapshotEntry> window(double tStart, double tEnd) const;

    Snapshot read(const SnapshotEntry& e) const;

    std::string creatorVersion() const;

    //- The first of the given /parameters attribute names present, as a
    //  number (an array attribute gives its Euclidean norm: g as a vector);
    //  false when none is present
    bool parameter
    (
        std::initializer_list<const char*> names,
        double& value,
        std::string* foundName = nullptr
    ) const;

    //- A string /parameters attribute, or "" when absent
    std::string stringParameter(const std::string& name) const;

    //- The resolved configuration text (/parameters attr "config"), or ""
    std::string configText() const;
};

} // namespace calibration
} // namespace demcore
