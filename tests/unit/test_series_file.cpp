// trimSeriesAfter: what a run continued from a checkpoint keeps of the series it appends to.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "SeriesFile.h"

namespace {

std::string tempPath(const std::string& name)
{
    return (testing::TempDir().empty() ? std::string("/tmp/") : testing::TempDir()) + "rfb_series_" + name;
}

void write(const std::string& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

std::string read(const std::string& path)
{
    std::stringstream s;
    s << std::ifstream(path, std::ios::binary).rdbuf();
    return s.str();
}

}  // namespace

TEST(SeriesFile, keeps_the_header_and_the_rows_up_to_the_checkpoint)
{
    const std::string path = tempPath("csv");
    write(path, "step,time,Cv\n100,0.1,0.9\n200,0.2,0.8\n300,0.3,0.7\n");
    std::string reason;
    ASSERT_TRUE(rfb::trimSeriesAfter(path, 200, reason)) << reason;
    EXPECT_EQ(read(path), "step,time,Cv\n100,0.1,0.9\n200,0.2,0.8\n");
    std::remove(path.c_str());
}

TEST(SeriesFile, reads_whitespace_rows_and_comment_lines)
{
    const std::string path = tempPath("dat");
    write(path, "# time  pressureDrop(Pa) inlet - outlet\n0.00015 12.5\n0.0003 13\n  0.00045 14\n");
    std::string reason;
    ASSERT_TRUE(rfb::trimSeriesAfter(path, 0.0003 + 0.5 * 0.00015, reason)) << reason;
    EXPECT_EQ(read(path), "# time  pressureDrop(Pa) inlet - outlet\n0.00015 12.5\n0.0003 13\n");
    std::remove(path.c_str());
}

TEST(SeriesFile, drops_a_row_cut_short_by_a_kill)
{
    const std::string path = tempPath("cut");
    write(path, "t,v\n1,10\n2,2");
    std::string reason;
    ASSERT_TRUE(rfb::trimSeriesAfter(path, 5, reason)) << reason;
    EXPECT_EQ(read(path), "t,v\n1,10\n");
    std::remove(path.c_str());
}

TEST(SeriesFile, leaves_a_complete_file_and_a_missing_one_alone)
{
    const std::string path = tempPath("same");
    write(path, "t,v\n1,10\n");
    std::string reason;
    ASSERT_TRUE(rfb::trimSeriesAfter(path, 1, reason)) << reason;
    EXPECT_EQ(read(path), "t,v\n1,10\n");
    std::remove(path.c_str());
    EXPECT_TRUE(rfb::trimSeriesAfter(tempPath("missing-never-written"), 1, reason));
}

TEST(SeriesFile, says_why_it_cannot_rewrite_and_keeps_the_file)
{
    // a folder where the temporary file would go: the rewrite fails, the file stays as it was
    const std::string path = tempPath("blocked");
    write(path, "t\n1\n2\n");
    std::remove((path + ".tmp").c_str());
    ASSERT_EQ(::mkdir((path + ".tmp").c_str(), 0755), 0);
    std::string reason;
    EXPECT_FALSE(rfb::trimSeriesAfter(path, 1, reason));
    EXPECT_NE(reason.find(path), std::string::npos) << reason;
    EXPECT_EQ(read(path), "t\n1\n2\n");
    ::rmdir((path + ".tmp").c_str());
    std::remove(path.c_str());
}
