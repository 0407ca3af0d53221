#include "FloatingPointReport.H"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace rfb
{

namespace
{
struct sigaction previous;
const char* phase = "the set-up";
char when[96] = "before the first time step";
char note[416] = "";

void report(int signal, siginfo_t* info, void* context)
{
    // only async-signal-safe calls: write() of text prepared outside the handler
    const char* parts[] = {"\ncfdDemFoam: floating-point exception (a NaN, an infinity or a division by zero) in ",
                           phase, ", ", when, ".\ncfdDemFoam: the run diverged there: the DEM time step against the "
                           "contact time, the CFD time step against the gas Courant number, or a voidage of 0 "
                           "(set minVoidage) are the usual causes; RFB_FPE_TRACE=1 adds OpenFOAM's stack trace.\n", note};
    for (const char* p : parts) { if (::write(STDERR_FILENO, p, std::strlen(p)) < 0) break; }
    if (std::getenv("RFB_FPE_TRACE") && (previous.sa_flags & SA_SIGINFO) && previous.sa_sigaction)
    {
        previous.sa_sigaction(signal, info, context);
    }
    else if (std::getenv("RFB_FPE_TRACE") && previous.sa_handler != SIG_DFL && previous.sa_handler != SIG_IGN
             && previous.sa_handler)
    {
        previous.sa_handler(signal);
    }
    ::_exit(3);
}
}

void installFloatingPointReport()
{
    struct sigaction action;
    std::memset(&action, 0, sizeof(action));
    action.sa_sigaction = report;
    action.sa_flags = SA_SIGINFO;
    sigemptyset(&action.sa_mask);
    sigaction(SIGFPE, &action, &previous);
}

void setFloatingPointContext(const char* now, double time, long timeIndex)
{
    phase = now;
    std::snprintf(when, sizeof(when), "time step %ld, t = %.9g s", timeIndex, time);
}

void setFloatingPointNote(const char* text)
{
    // "cfdDemFoam: " + text + newline, or nothing
    if (!text || !*text) { note[0] = '\0'; return; }
    std::snprintf(note, sizeof(note), "cfdDemFoam: %.400s\n", text);
}

} // namespace rfb
