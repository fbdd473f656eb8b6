#include "cg/cgWindow.hpp"
#include "cg/steadyState.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

CgWindow selectWindow(const SnapshotFile& file, const CgSettings& settings)
{
    CgWindow win;
    double tStart = settings.tStart;
    if (settings.steadyStart)
    {
        const SteadyState st = detectSteadyState(file);
        win.steadyStateMessage = st.message;
        if (!st.found)
        {
            throw std::runtime_error("snapshot file '" + file.path()
                + "': tStart = auto: " + st.message + "; give tStart");
        }
        tStart = std::max(tStart, st.tStart);
    }
    const std::vector<SnapshotEntry> all = file.window(tStart, settings.tEnd);
    for (std::size_t k = 0; k < all.size(); k += settings.stride)
    {
        win.snapshots.push_back(all[k]);
    }
    if (win.snapshots.empty())
    {
        std::ostringstream os;
        os << "snapshot file '" << file.path() << "': no snapshot in the time "
           << "window [" << settings.tStart << ", " << settings.tEnd << "] s ("
           << file.entries().size() << " snapshots";
        if (!file.entries().empty())
        {
            os << " from t = " << file.entries().front().time << " to "
               << file.entries().back().time << " s";
        }
        os << ")";
        throw std::runtime_error(os.str());
    }
    return win;
}

} // namespace calibration
} // namespace demcore
