// A restarted run continues bit-identically in serial: frame angle, coating state, contacts.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "liggghts_session.h"

using rfbtest::LiggghtsSession;

namespace {

const std::vector<std::string> fixes = {
    "fix integrate all nve/sphere",
    "fix wall all wall/gran model hooke/stiffness tangential history "
    "primitive type 2 ycylinder 0.02 0 0 absolute_damping on",
    "fix front all wall/gran model hooke/stiffness tangential history "
    "primitive type 2 yplane -0.005 absolute_damping on",
    "fix back all wall/gran model hooke/stiffness tangential history "
    "primitive type 2 yplane 0.005 absolute_damping on",
    "fix frame all rotating/frame omega 0 40.4 0 gravity 9.81 0 0 -1",
    "fix spray all spray/coating cone apex 0 0 0 axis 0 0 1 height 0.0195 halfangle 30 frame frame"};

void addBed(LiggghtsSession& session)
{
    int tag = 1;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
            session.addParticle(tag++, {-0.006 + 0.004 * i, -0.002 + 0.002 * j, 0.012 - 0.0001 * i},
                                {0.01 * j, 0, 0});
}

struct Snapshot {
    std::vector<double> values;
    double deposited = 0.0;  // spray mass deposited on the bed: the test needs some
};

Snapshot snapshot(LiggghtsSession& session)
{
    Snapshot s;
    for (int tag = 1; tag <= session.count(); ++tag) {
        const auto x = session.position(tag), v = session.velocity(tag);
        for (double value : {x.x, x.y, x.z, v.x, v.y, v.z}) s.values.push_back(value);
        for (int c = 0; c < 5; ++c) s.values.push_back(session.fixPerAtom("spray", tag, c));
    }
    s.values.push_back(session.fixScalar("frame"));
    // the fix's whole global vector (fix_spray_coating.h: Output, 10 values)
    for (int k = 0; k < 10; ++k) s.values.push_back(session.fixVector("spray", k));
    s.deposited = session.fixVector("spray", 7);  // DEPOSITED
    return s;
}

}  // namespace

TEST(Restart, restarted_run_continues_bit_identically)
{
    const std::string file = rfbtest::temporaryPath("bed.restart");
    Snapshot straight;
    {
        LiggghtsSession session;
        session.paperSetup(0.03);
        addBed(session);
        session.commands(fixes);
        session.command("run 3000");
        session.command("write_restart " + file);
        session.command("run 3000");
        straight = snapshot(session);
    }
    Snapshot restarted;
    {
        LiggghtsSession session;
        session.command("atom_modify map array");  // not kept in restart files
        session.command("read_restart " + file);
        // property/global fixes are not restored by read_restart: re-issue
        // (docs/dependencies.md#liggghts-at-run-time).
        session.commands({"newton off", "atom_modify sort 0 0", "neighbor 0.0005 bin", "neigh_modify delay 0",
                          "communicate single vel yes"});
        session.paperContactLaw();
        session.commands(fixes);
        session.command("run 3000");
        restarted = snapshot(session);
    }
    std::remove(file.c_str());
    EXPECT_GT(straight.deposited, 0.0) << "the bed never met the spray: the test would prove little";
    ASSERT_EQ(straight.values.size(), restarted.values.size());
    for (size_t i = 0; i < straight.values.size(); ++i)
        EXPECT_EQ(straight.values[i], restarted.values[i]) << "value " << i;
}

TEST(Restart, coating_csv_continues_after_restart)
{
    const std::string file = rfbtest::temporaryPath("csv.restart"), csv = rfbtest::temporaryPath("series.csv");
    const std::string spray = "fix spray all spray/coating cone apex 0 0 0 axis 0 0 1 height 0.05 halfangle 30 "
                              "file " + csv + " every 100";
    {
        LiggghtsSession session;
        session.paperSetup(0.1);
        session.addParticle(1, {0, 0, 0.01}, {0, 0, 0});
        session.commands({"fix integrate all nve/sphere", spray, "run 300", "write_restart " + file});
    }
    {
        LiggghtsSession session;
        session.commands({"atom_modify map array", "read_restart " + file, "newton off",
                          "communicate single vel yes"});
        session.paperContactLaw();
        session.commands({"fix integrate all nve/sphere", spray, "run 200"});
    }
    std::ifstream in(csv);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::remove(file.c_str());
    std::remove(csv.c_str());
    ASSERT_EQ(lines.size(), 1u + 3u + 2u) << "one header, rows of both runs";
    EXPECT_EQ(lines[0].rfind("step,", 0), 0u);
    EXPECT_EQ(lines[4].rfind("400,", 0), 0u);
    EXPECT_EQ(lines[5].rfind("500,0.0075,500,", 0), 0u) << lines[5];  // C_m kept across the restart
}

TEST(Restart, coating_csv_drops_rows_after_an_earlier_checkpoint)
{
    // Checkpoint at 300, the first run goes on to 600; continuing from the checkpoint recomputes
    // 400-600, so the file must not keep the first run's rows after 300 (no step twice).
    const std::string file = rfbtest::temporaryPath("csv.checkpoint"), csv = rfbtest::temporaryPath("rerun.csv");
    const std::string spray = "fix spray all spray/coating cone apex 0 0 0 axis 0 0 1 height 0.05 halfangle 30 "
                              "file " + csv + " every 100";
    {
        LiggghtsSession session;
        session.paperSetup(0.1);
        session.addParticle(1, {0, 0, 0.01}, {0, 0, 0});
        session.commands({"fix integrate all nve/sphere", spray, "run 300", "write_restart " + file, "run 300"});
    }
    {
        LiggghtsSession session;
        session.commands({"atom_modify map array", "read_restart " + file, "newton off",
                          "communicate single vel yes"});
        session.paperContactLaw();
        session.commands({"fix integrate all nve/sphere", spray, "run 200"});
    }
    std::ifstream in(csv);
    std::vector<std::string> steps;
    for (std::string line; std::getline(in, line);) steps.push_back(line.substr(0, line.find(',')));
    std::remove(file.c_str());
    std::remove(csv.c_str());
    const std::vector<std::string> expected{"step", "100", "200", "300", "400", "500"};
    EXPECT_EQ(steps, expected);
}
