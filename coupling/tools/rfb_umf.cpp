// rfb-umf: minimum fluidization velocity of the paper's particles (Wen & Yu), for a rotating
// bed at G times gravity at the distributor or for the conventional bed (1 G). For the rotating
// bed also the packed annulus' own u_mf (Ergun integrated with U = u0 R / r: whole bed and free
// surface) and, at u0, how far the homogeneously expanded bed reaches towards the axis against
// the bag filter (coupling/BedExpansion.h, the paper's Ergun / Wen & Yu drag).
//   rfb-umf [--G 10] [--radius 0.06] [--diameter 2e-3] [--density 1373] [--gas-density 1.205]
//           [--viscosity 1.8e-5] [--multiple 1.8] [--inner-radius 0.048] [--voidage 0.4]
//           [--filter 0.02] [--umf wenyu|annulus]
// --umf picks the u_mf that --multiple scales: Wen & Yu at omega^2 R (docs/design.md#u_mf, the default)
// or the packed annulus' (which a simulated pressure ramp reproduces: validation/rfb_umf_ramp.py).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "BedExpansion.h"
#include "DragLaws.h"
#include "MinimumFluidization.h"

namespace {
const char* const kUsage =
    "usage: rfb-umf [--G N] [--radius R] [--diameter D] [--density RHO_P] [--gas-density RHO_F] [--viscosity MU]\n"
    "               [--multiple M] [--inner-radius R_I] [--voidage EPS] [--filter R_F] [--umf wenyu|annulus]\n"
    "               [--umf-value U]\n"
    "defaults: G 1 (conventional bed), R 0.06 m, d 2e-3 m, rho_p 1373, rho_f 1.205 kg/m3, mu 1.8e-5 Pa s,\n"
    "M 1.8, packed bed r_i 0.048 m with voidage 0.4, bag filter 0.02 m, u_mf by Wen & Yu at omega^2 R;\n"
    "--umf-value U: u0 = M U with a measured u_mf U (m/s), e.g. from validation/rfb_umf_ramp.py\n";

[[noreturn]] void usage(const std::string& problem)
{
    std::fprintf(stderr, "rfb-umf: %s\n%s", problem.c_str(), kUsage);
    std::exit(2);
}

double number(const char* option, const char* text)
{
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(value) || !(value > 0.0))
        usage(std::string("option ") + option + " expects a positive number, got '" + text + "'");
    return value;
}
}  // namespace

int main(int argc, char** argv)
{
    double g = 1.0, radius = 0.06, multiple = 1.8, innerRadius = 0.048, voidage = 0.4, filter = 0.02;
    double measured = 0.0;  // m/s; 0: none given
    std::string definition = "wenyu";
    rfb::FluidizationInput in{2e-3, 1373.0, 1.205, 1.8e-5, 9.81};
    for (int i = 1; i < argc; ++i) {
        const char* option = argv[i];
        if (!std::strcmp(option, "-h") || !std::strcmp(option, "--help")) {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (i + 1 >= argc) usage(std::string("option ") + option + " needs a value");
        const char* value = argv[++i];
        if (!std::strcmp(option, "--G")) g = number(option, value);
        else if (!std::strcmp(option, "--radius")) radius = number(option, value);
        else if (!std::strcmp(option, "--diameter")) in.diameter = number(option, value);
        else if (!std::strcmp(option, "--density")) in.particleDensity = number(option, value);
        else if (!std::strcmp(option, "--gas-density")) in.fluidDensity = number(option, value);
        else if (!std::strcmp(option, "--viscosity")) in.viscosity = number(option, value);
        else if (!std::strcmp(option, "--multiple")) multiple = number(option, value);
        else if (!std::strcmp(option, "--inner-radius")) innerRadius = number(option, value);
        else if (!std::strcmp(option, "--voidage")) voidage = number(option, value);
        else if (!std::strcmp(option, "--filter")) filter = number(option, value);
        else if (!std::strcmp(option, "--umf")) definition = value;
        else if (!std::strcmp(option, "--umf-value")) measured = number(option, value);
        else usage(std::string("unknown option ") + option);
    }
    if (definition != "wenyu" && definition != "annulus")
        usage("option --umf expects wenyu or annulus, got '" + definition + "'");
    if (definition == "annulus" && g == 1.0) usage("option --umf annulus needs a rotating bed (--G other than 1)");
    if (measured > 0.0 && g == 1.0) usage("option --umf-value needs a rotating bed (--G other than 1)");
    if (!(voidage < 1.0)) usage("option --voidage expects a value below 1");
    if (!(innerRadius < radius)) usage("option --inner-radius must be below --radius");
    if (!(filter < innerRadius)) usage("option --filter must be below --inner-radius");
    in.acceleration = g * 9.81;
    const double wenYu = rfb::minimumFluidizationVelocity(in);
    const double omega = std::sqrt(in.acceleration / radius);
    std::printf("G = %g (acceleration %g m/s2%s)\n", g, in.acceleration, g == 1.0 ? ", conventional bed" : "");
    if (g != 1.0) std::printf("omega = %.6g rad/s at R = %g m\n", omega, radius);
    std::printf("Ar = %.6g\nu_mf = %.6g m/s (Wen & Yu)\n", rfb::archimedesNumber(in), wenYu);
    double umf = wenYu;
    if (g != 1.0) {
        const rfb::AnnularBed bed{radius, innerRadius, voidage, omega, in.diameter, in.particleDensity,
                                  in.fluidDensity, in.viscosity};
        const double whole = rfb::packedAnnulusMinimumFluidization(bed), surface = rfb::surfaceMinimumFluidization(bed);
        std::printf("u_mf = %.6g m/s (annulus: Ergun over the packed bed r_i = %g m, eps = %g, with U = u0 R / r, "
                    "equal to its weight; %.3f of Wen & Yu's); its free surface moves from %.6g m/s\n",
                    whole, innerRadius, voidage, whole / wenYu, surface);
        if (definition == "annulus") umf = whole;
        if (measured > 0.0) {
            umf = measured;
            std::printf("u_mf = %.6g m/s (given: measured; %.3f of the annulus', %.3f of Wen & Yu's)\n", measured,
                        measured / whole, measured / wenYu);
        }
        const rfb::BedExpansion expanded = rfb::expandAnnularBed(bed, rfb::dragErgunWenYu, multiple * umf);
        std::printf("at u0, homogeneously expanded (Ergun / Wen & Yu, paper eqs. 5, 6, 13, 14): inner radius %.4g m, "
                    "surface voidage %.3f; a lone particle is held down to r = %.4g m; filter at %g m\n",
                    expanded.innerRadius, expanded.surfaceVoidage, expanded.elutriationRadius, filter);
        if (expanded.elutriates || expanded.elutriationRadius >= filter)
            std::printf("warning: at u0 particles blown inside r = %.4g m are carried onto the filter%s\n",
                        expanded.elutriationRadius,
                        expanded.elutriates ? ", and the expanded bed does not fit outside it" : "");
        else if (expanded.innerRadius < filter + 5 * in.diameter)
            std::printf("warning: at u0 the expanded bed reaches within 5 particle diameters of the filter: "
                        "bubbles will throw particles onto it\n");
    }
    std::printf("u0 = %g u_mf = %.6g m/s\n", multiple, multiple * umf);
    return 0;
}
