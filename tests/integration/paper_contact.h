// The paper's contact law exactly as the cases read it: cases/common/paper_dem.in and
// contact_law.in through LIGGGHTS `include`, so that a test checks the numbers the runs use
// rather than a copy of them.
#pragma once

#include <fstream>
#include <memory>
#include <string>

#include "Vector3.h"
#include "liggghts_session.h"

namespace rfbtest {

// Box of half-width `half` (m) with the three atom types of paper_dem.in (1 particles,
// 2 cylinder, 3 covers), then paper_dem.in and contact_law.in. A restitution > 0 is pre-set as
// `variable eOverride index ...`, which paper_dem.in keeps (its documented override).
void includePaperContactLaw(LiggghtsSession& session, double half, double restitution = 0.0);

// Value of an equal-style variable defined by the included files (e.g. "kn", "mp", "dt").
double variable(LiggghtsSession& session, const std::string& name);

// A particle of paper_dem.in's diameter and density, with velocity and angular velocity.
void addPaperParticle(LiggghtsSession& session, int tag, const rfb::Vector3& x, const rfb::Vector3& v,
                      const rfb::Vector3& spin = {});
rfb::Vector3 angularVelocity(const LiggghtsSession& session, int tag);
void setAngularVelocity(LiggghtsSession& session, int tag, const rfb::Vector3& spin);

// An open CSV file in the folder named by RFB_BENCHMARK_OUT, or null when it is not set: the
// benchmark tests write the points that validation/dem_benchmarks.py plots.
std::unique_ptr<std::ofstream> benchmarkCsv(const std::string& name, const std::string& header);

}  // namespace rfbtest
