#include "io/snapshotFile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

namespace
{

std::vector<Eigen::Vector3d> toVectors
(
    const H5Array<double>& a,
    std::size_t expectedRows,
    const std::string& file,
    const std::string& name
)
{
    const bool empty = a.values.empty() && expectedRows == 0;
    if (!empty && (a.shape.size() != 2 || a.shape[1] != 3
                   || a.shape[0] != expectedRows))
    {
        throw std::runtime_error
        (
            "snapshot file '" + file + "': dataset '" + name
          + "' must have shape [" + std::to_string(expectedRows)
          + ",3] (layout version 1)"
        );
    }
    std::vector<Eigen::Vector3d> v(expectedRows);
    for (std::size_t i = 0; i < expectedRows; ++i)
    {
        v[i] = Eigen::Vector3d(a.values[3*i], a.values[3*i + 1],
                               a.values[3*i + 2]);
    }
    return v;
}

template<class T>
void checkLength
(
    const H5Array<T>& a,
    std::size_t n,
    const std::string& file,
    const std::string& name
)
{
    if (a.values.size() != n)
    {
        throw std::runtime_error
        (
            "snapshot file '" + file + "': dataset '" + name + "' has "
          + std::to_string(a.values.size()) + " entries, expected "
          + std::to_string(n)
        );
    }
}

} // namespace


SnapshotFile::SnapshotFile(const std::string& path)
:
    file_(H5File::openRead(path))
{
    if (!file_.hasAttribute("/", "layout")
     || file_.readAttributeString("/", "layout") != "demCore-snapshots")
    {
        throw std::runtime_error
        (
            "snapshot file '" + path + "': root attribute 'layout' is not "
            "'demCore-snapshots' (not a demCore snapshot file)"
        );
    }
    const double version = file_.readAttributeDouble("/", "layoutVersion");
    if (version != 1)
    {
        throw std::runtime_error
        (
            "snapshot file '" + path + "': layoutVersion = "
          + std::to_string(version) + ", this reader knows version 1"
        );
    }

    particles_.id = file_.readInt64("/particles/id").values;
    particles_.radius = file_.readDouble("/particles/radius").values;
    particles_.mass = file_.readDouble("/particles/mass").values;
    particles_.kind = file_.readInt8("/particles/kind").values;
    const std::size_t n = particles_.radius.size();
    if (particles_.id.size() != n || particles_.mass.size() != n
     || particles_.kind.size() != n)
    {
        throw std::runtime_error
        (
            "snapshot file '" + path + "': /particles/{id,radius,mass,kind} "
            "differ in length"
        );
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(particles_.radius[i] > 0) || !(particles_.mass[i] > 0))
        {
            throw std::runtime_error
            (
                "snapshot file '" + path + "': particle " + std::to_string(i)
              + " has radius " + std::to_string(particles_.radius[i])
              + " and mass " + std::to_string(particles_.mass[i])
              + " (both must be > 0)"
            );
        }
    }
    if (file_.exists("/walls/name"))
    {
        walls_ = file_.readStrings("/walls/name");
    }

    if (file_.exists("/snapshots"))
    {
        for (const std::string& s : file_.members("/snapshots"))
        {
            const std::string g = "/snapshots/" + s;
            entries_.push_back({s, file_.readAttributeDouble(g, "time")});
        }
    }
    std::stable_sort
    (
        entries_.begin(), entries_.end(),
        [](const SnapshotEntry& a, const SnapshotEntry& b)
        { return a.time < b.time; }
    );
}

std::vector<SnapshotEntry> SnapshotFile::window(double tStart, double tEnd) const
{
    // a snapshot written at t = tStart or tEnd up to round-off belongs to
    // the window (an infinite bound has no round-off: with the default
    // tStart = -inf the tolerance was infinite and tEnd was ignored)
    auto eps = [](double t)
    {
        return std::isfinite(t) ? 1e-9*std::max(1.0, std::abs(t)) : 0.0;
    };
    const double lo = tStart - eps(tStart), hi = tEnd + eps(tEnd);
    std::vector<SnapshotEntry> w;
    for (const SnapshotEntry& e : entries_)
    {
        if (e.time >= lo && e.time <= hi)
        {
            w.push_back(e);
        }
    }
    return w;
}

Snapshot SnapshotFile::read(const SnapshotEntry& e) const
{
    const std::string g = "/snapshots/" + e.name + "/";
    const std::string& f = path();
    const std::size_t n = particles_.size();
    Snapshot s;
    s.name = e.name;
    s.time = e.time;
    if (file_.hasAttribute(g, "step"))
    {
        s.step = static_cast<std::int64_t>
        (
            file_.readAttributeDouble(g, "step")
        );
    }
    s.position = toVectors(file_.readDouble(g + "position"), n, f,
                           g + "position");
    s.velocity = toVectors(file_.readDouble(g + "velocity"), n, f,
                           g + "velocity");
    if (file_.exists(g + "angularVelocity"))
    {
        s.angularVelocity = toVectors(file_.readDouble(g + "angularVelocity"),
                                      n, f, g + "angularVelocity");
    }

    const H5Array<std::int32_t> ci = file_.readInt32(g + "contact_i");
    const std::size_t nc = ci.values.size();
    const H5Array<std::int32_t> cj = file_.readInt32(g + "contact_j");
    checkLength(cj, nc, f, g + "contact_j");
    s.contactI = ci.values;
    s.contactJ = cj.values;
    s.contactForce = toVectors(file_.readDouble(g + "contact_force"), nc, f,
                               g + "contact_force");
    s.contactBranch = toVectors(file_.readDouble(g + "contact_branch"), nc, f,
                                g + "contact_branch");
    if (file_.exists(g + "contact_point"))
    {
        s.contactPoint = toVectors(file_.readDouble(g + "contact_point"), nc,
                                   f, g + "contact_point");
    }
    if (file_.exists(g + "contact_bridge"))
    {
        const H5Array<std::int8_t> b = file_.readInt8(g + "contact_bridge");
        checkLength(b, nc, f, g + "contact_bridge");
        s.contactBridge = b.values;
    }
    const std::int32_t nw = static_cast<std::int32_t>(walls_.size());
    for (std::size_t c = 0; c < nc; ++c)
    {
        const std::int32_t i = s.contactI[c];
        const std::int32_t j = s.contactJ[c];
        const bool badI = i < 0 || static_cast<std::size_t>(i) >= n;
        const bool badJ = j >= 0 ? static_cast<std::size_t>(j) >= n
                                 : (nw > 0 && -1 - j >= nw);
        if (badI || badJ)
        {
            throw std::runtime_error
            (
                "snapshot file '" + f + "': " + g + " contact "
              + std::to_string(c) + " refers to i = " + std::to_string(i)
              + ", j = " + std::to_string(j) + " (allowed i in [0,"
              + std::to_string(n) + "), j in [-" + std::to_string(nw)
              + "," + std::to_string(n) + "))"
            );
        }
    }
    return s;
}

std::string SnapshotFile::creatorVersion() const
{
    if (file_.hasAttribute("/", "creatorVersion"))
    {
        return file_.readAttributeString("/", "creatorVersion");
    }
    return "unknown";
}

bool SnapshotFile::parameter
(
    std::initializer_list<const char*> names,
    double& value,
    std::string* foundName
) const
{
    for (const char* name : names)
    {
        if (!file_.hasAttribute("/parameters", name)
         || file_.attributeIsString("/parameters", name))
        {
            continue;
        }
        const std::vector<double> v =
            file_.readAttributeNumbers("/parameters", name);
        double s = 0;
        for (double x : v)
        {
            s += x*x;
        }
        value = v.size() == 1 ? v[0] : std::sqrt(s);
        if (foundName)
        {
            *foundName = name;
        }
        return true;
    }
    return false;
}

std::string SnapshotFile::stringParameter(const std::string& name) const
{
    if (file_.hasAttribute("/parameters", name)
     && file_.attributeIsString("/parameters", name))
    {
        return file_.readAttributeString("/parameters", name);
    }
    return std::string();
}

std::string SnapshotFile::configText() const
{
    if (file_.hasAttribute("/parameters", "config"))
    {
        return file_.readAttributeString("/parameters", "config");
    }
    return std::string();
}

} // namespace calibration
} // namespace demcore
