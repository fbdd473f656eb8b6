#include "demcore/io/Progress.hpp"
#include <cstdio>
#include <unistd.h>

namespace demcore
{

Progress::Progress(double endTime, double logInterval, bool terminal, std::ostream& out)
    : end_(endTime), interval_(terminal ? 0.5 : logInterval), tty_(terminal), out_(out),
      last_(Clock::now()), start_(last_)
{}

bool Progress::stdoutIsTerminal() { return isatty(STDOUT_FILENO) == 1; }

void Progress::update(const System& sys, bool force)
{
    const auto now = Clock::now();
    const double dtWall = std::chrono::duration<double>(now - last_).count();
    if (lastStep_ < 0) { lastStep_ = sys.stepCount(); last_ = now; if (!force) return; }
    if (!force && dtWall < interval_) return;
    if (dtWall > 0.0 && sys.stepCount() > lastStep_) rate_ = double(sys.stepCount() - lastStep_)/dtWall;
    last_ = now;
    lastStep_ = sys.stepCount();
    const double dt = sys.settings().dt;
    const double left = rate_ > 0.0 ? (end_ - sys.time())/dt/rate_ : 0.0;
    const long eta = long(left > 0.0 ? left : 0.0);
    char line[256];
    std::snprintf(line, sizeof(line),
                  "t = %.4f s (%5.1f%%) | %.0f steps/s | ETA %02ld:%02ld:%02ld | E_kin %.3e J | contacts %zu | bridges %zu",
                  sys.time(), end_ > 0.0 ? 100.0*sys.time()/end_ : 100.0, rate_, eta/3600, (eta/60)%60, eta%60,
                  sys.kineticEnergy(), sys.contacts(), sys.bridges());
    if (tty_) out_ << "\r" << line << "\x1b[K" << std::flush;
    else out_ << "demCore: " << line << std::endl;
}

void Progress::finish(const System& sys)
{
    update(sys, true);
    if (tty_) out_ << std::endl;
}

} // namespace demcore
