// Time-series text files (CSV or whitespace-separated, one row per output time) that a run
// continued from a checkpoint appends to: the rows written after the checkpoint by the run
// that stopped are recomputed, so they are dropped first, else they would appear twice.
#pragma once

#include <string>

namespace rfb {

// Rewrite the file at `path` keeping its header and comment lines (those that do not start
// with a number) and the rows whose first column is <= `last`; a last line without a newline
// (a row cut short by a kill) is dropped too. Written whole to `path`.tmp, then renamed, so
// the file is either the old one or the trimmed one. A missing file is fine (nothing to keep).
// Returns false and sets `reason` when the file cannot be read or rewritten.
bool trimSeriesAfter(const std::string& path, double last, std::string& reason);

}  // namespace rfb
