#include "argument_parser.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "error.h"

namespace rfb {

ArgumentParser::ArgumentParser(LAMMPS_NS::Error* error, const char* style, int narg, char** arg,
                               int first)
    : error_(error), style_(style), narg_(narg), arg_(arg), next_(first)
{
}

const char* ArgumentParser::keyword() { return arg_[next_++]; }

void ArgumentParser::fail(const char* keyword, const std::string& problem) const
{
    const std::string message = "Illegal fix " + style_ + " command: keyword '" + keyword + "' " + problem;
    error_->all(FLERR, message.c_str());
    std::abort();  // error->all does not return; keeps [[noreturn]] honest
}

const char* ArgumentParser::take(const char* keyword, const char* usage)
{
    if (next_ >= narg_) fail(keyword, std::string("is missing a value (usage: ") + usage + ")");
    return arg_[next_++];
}

double ArgumentParser::number(const char* keyword, const char* usage)
{
    const char* text = take(keyword, usage);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(value))
        fail(keyword, std::string("expects a number, got '") + text + "' (usage: " + usage + ")");
    return value;
}

double ArgumentParser::positive(const char* keyword, const char* usage)
{
    const double value = number(keyword, usage);
    if (!(value > 0.0)) fail(keyword, std::string("must be > 0 (usage: ") + usage + ")");
    return value;
}

long ArgumentParser::integer(const char* keyword, const char* usage, long minimum)
{
    const char* text = take(keyword, usage);
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno == ERANGE)
        fail(keyword, std::string("expects an integer, got '") + text + "' (usage: " + usage + ")");
    if (value < minimum)
        fail(keyword, std::string("must be >= ") + std::to_string(minimum) + " (usage: " + usage + ")");
    return value;
}

bool ArgumentParser::yesNo(const char* keyword, const char* usage)
{
    const char* text = take(keyword, usage);
    if (std::strcmp(text, "yes") == 0) return true;
    if (std::strcmp(text, "no") == 0) return false;
    fail(keyword, std::string("expects yes or no, got '") + text + "'");
}

const char* ArgumentParser::word(const char* keyword, const char* usage)
{
    return take(keyword, usage);
}

}  // namespace rfb
