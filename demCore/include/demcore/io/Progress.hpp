#pragma once
// Progress: on a terminal, one line rewritten in place (simulated time,
// percent, steps per second, ETA, kinetic energy, contacts, bridges); when
// not a terminal, the same as a log line every logInterval wall seconds.
#include "demcore/sim/System.hpp"
#include <chrono>
#include <ostream>

namespace demcore
{

class Progress
{
public:
    Progress(double endTime, double logInterval, bool terminal, std::ostream& out);
    //- Report if due (or always when force)
    void update(const System& sys, bool force = false);
    //- End the terminal line
    void finish(const System& sys);

    static bool stdoutIsTerminal();

private:
    using Clock = std::chrono::steady_clock;
    double end_, interval_;
    bool tty_;
    std::ostream& out_;
    Clock::time_point last_, start_;
    std::int64_t lastStep_ = -1;
    double rate_ = 0.0;
};

} // namespace demcore
