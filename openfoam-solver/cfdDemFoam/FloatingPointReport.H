/*---------------------------------------------------------------------------*\
Description
    A clear message when a floating-point exception stops cfdDemFoam.

    OpenFOAM traps invalid operations, division by zero and overflow
    (FOAM_SIGFPE, on by default), so the first NaN or infinity anywhere (the
    DEM, the voidage, the gas solve, the forces) stops the run at once; its own
    handler prints a stack trace. This one first says in which part of the
    step and at which time it happened and what to check, then exits with
    status 3 (RFB_FPE_TRACE=1: then OpenFOAM's stack trace and abort as well).

    The checks of CfdDemCoupling (non-finite particles, forces) catch the same
    when the trap is off (FOAM_SIGFPE=false).
\*---------------------------------------------------------------------------*/
#ifndef FloatingPointReport_H
#define FloatingPointReport_H

namespace rfb
{

// Install the report (after OpenFOAM's handler: call it after setRootCase).
void installFloatingPointReport();

// What the step is doing now (a literal, kept by pointer) and its time and index.
void setFloatingPointContext(const char* phase, double time, long timeIndex);

// A line the report adds after its own (copied; truncated to 400 characters), for what the
// solver knows makes an exception likely (CfdDemCoupling: nearly full cells); "" clears it.
void setFloatingPointNote(const char* note);

} // namespace rfb

#endif
