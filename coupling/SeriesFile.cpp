#include "SeriesFile.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace rfb {

namespace {

// The first column of a data row, or false for a header or comment line.
bool firstNumber(const std::string& line, double& value)
{
    const char* begin = line.c_str();
    while (*begin == ' ' || *begin == '\t') ++begin;
    char* end = nullptr;
    value = std::strtod(begin, &end);
    return end != begin && (*end == ',' || *end == ' ' || *end == '\t' || *end == '\n' || *end == '\r' || *end == '\0');
}

}  // namespace

bool trimSeriesAfter(const std::string& path, double last, std::string& reason)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) return true;  // nothing written yet
    std::stringstream whole;
    whole << in.rdbuf();
    if (in.bad()) {
        reason = "cannot read " + path + ": " + std::strerror(errno);
        return false;
    }
    const std::string text = whole.str();
    std::string kept;
    bool dropped = false;
    size_t from = 0;
    while (from < text.size()) {
        const size_t newline = text.find('\n', from);
        if (newline == std::string::npos) {  // cut short: not a whole row
            dropped = true;
            break;
        }
        const std::string line = text.substr(from, newline + 1 - from);
        double value = 0;
        if (!firstNumber(line, value) || value <= last) kept += line;
        else dropped = true;
        from = newline + 1;
    }
    if (!dropped) return true;
    const std::string tmp = path + ".tmp";
    std::FILE* out = std::fopen(tmp.c_str(), "wb");
    bool ok = out != nullptr && std::fwrite(kept.data(), 1, kept.size(), out) == kept.size();
    if (out) ok = (std::fclose(out) == 0) && ok;
    if (ok) ok = std::rename(tmp.c_str(), path.c_str()) == 0;
    if (!ok) {
        reason = "cannot rewrite " + path + " without the rows after " + std::to_string(last) + ": " + std::strerror(errno);
        std::remove(tmp.c_str());
    }
    return ok;
}

}  // namespace rfb
