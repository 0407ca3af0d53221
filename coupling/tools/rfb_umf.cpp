// rfb-umf: minimum fluidization velocity of the paper's particles (Wen & Yu), for a rotating
// bed at G times gravity at the distributor or for the conventional bed (1 G).
//   rfb-umf [--G 10] [--radius 0.06] [--diameter 2e-3] [--density 1373] [--gas-density 1.205]
//           [--viscosity 1.8e-5] [--multiple 1.8]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "MinimumFluidization.h"

namespace {
[[noreturn]] void usage(const std::string& problem)
{
    std::fprintf(stderr, "rfb-umf: %s\nusage: rfb-umf [--G N] [--radius R] [--diameter D] [--density RHO_P] "
                         "[--gas-density RHO_F] [--viscosity MU] [--multiple M]\n", problem.c_str());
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
    double g = 1.0, radius = 0.06, multiple = 1.8;
    rfb::FluidizationInput in{2e-3, 1373.0, 1.205, 1.8e-5, 9.81};
    for (int i = 1; i < argc; ++i) {
        const char* option = argv[i];
        if (i + 1 >= argc) usage(std::string("option ") + option + " needs a value");
        const char* value = argv[++i];
        if (!std::strcmp(option, "--G")) g = number(option, value);
        else if (!std::strcmp(option, "--radius")) radius = number(option, value);
        else if (!std::strcmp(option, "--diameter")) in.diameter = number(option, value);
        else if (!std::strcmp(option, "--density")) in.particleDensity = number(option, value);
        else if (!std::strcmp(option, "--gas-density")) in.fluidDensity = number(option, value);
        else if (!std::strcmp(option, "--viscosity")) in.viscosity = number(option, value);
        else if (!std::strcmp(option, "--multiple")) multiple = number(option, value);
        else usage(std::string("unknown option ") + option);
    }
    in.acceleration = g * 9.81;
    const double umf = rfb::minimumFluidizationVelocity(in);
    const double omega = std::sqrt(in.acceleration / radius);
    std::printf("G = %g (acceleration %g m/s2%s)\n", g, in.acceleration,
                g == 1.0 ? ", conventional bed" : "");
    if (g != 1.0) std::printf("omega = %.6g rad/s at R = %g m\n", omega, radius);
    std::printf("Ar = %.6g\nu_mf = %.6g m/s (Wen & Yu)\nu0 = %g u_mf = %.6g m/s\n", rfb::archimedesNumber(in), umf,
                multiple, multiple * umf);
    return 0;
}
