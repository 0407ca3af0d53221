// Strict parsing of a fix's keyword arguments: every failure names the style and keyword.
#pragma once

#include <string>

namespace LAMMPS_NS {
class Error;
}

namespace rfb {

class ArgumentParser {
public:
    ArgumentParser(LAMMPS_NS::Error* error, const char* style, int narg, char** arg, int first);

    bool done() const { return next_ >= narg_; }
    const char* keyword();  // the next keyword; advances past it
    const char* peek() const { return arg_[next_]; }  // the next word, not consumed
    // Values of the keyword just read; fail naming the keyword when missing or malformed.
    double number(const char* keyword, const char* usage);
    double positive(const char* keyword, const char* usage);
    long integer(const char* keyword, const char* usage, long minimum);
    bool yesNo(const char* keyword, const char* usage);
    const char* word(const char* keyword, const char* usage);
    // Report a problem with `keyword` (never returns).
    [[noreturn]] void fail(const char* keyword, const std::string& problem) const;

private:
    const char* take(const char* keyword, const char* usage);

    LAMMPS_NS::Error* error_;
    std::string style_;
    int narg_;
    char** arg_;
    int next_;
};

}  // namespace rfb
