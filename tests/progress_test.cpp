// The progress reporter (core/progress.hpp) on a clock the test moves: a
// short job says nothing, a long one says how far it is and how long is
// left, plain lines off a terminal and one redrawn line on it, --progress
// and --quiet force and silence it; and the subcommands keep it on stderr.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/progress.hpp"
#include "run_whitted.hpp"

namespace {

using whitted::Progress;
using whitted::ProgressMode;
using whitted::ProgressOptions;
using whitted::test::contains;

struct Clocked {
    double now = 0.0;
    ProgressOptions options(ProgressMode mode, bool terminal) {
        ProgressOptions o;
        o.mode = mode;
        o.terminal = terminal;
        o.width = 200;
        o.ticker = false;
        o.clock = [this] { return now; };
        return o;
    }
};

TEST(Progress, ShortJobSaysNothing) {
    for (bool terminal : {false, true}) {
        Clocked c;
        std::ostringstream out;
        {
            Progress p("render", 4, "tiles", c.options(ProgressMode::Auto, terminal), out);
            for (int i = 0; i < 4; ++i) {
                c.now += 0.2;
                p.advance();
                p.tick();
            }
            p.finish();
        }
        EXPECT_EQ(out.str(), "") << terminal;
    }
}

TEST(Progress, PlainLinesEveryFewSecondsWithShareAndTimeLeft) {
    Clocked c;
    std::ostringstream out;
    Progress p("reference", 10, "rows", c.options(ProgressMode::Auto, false), out);
    c.now = 2.0;
    p.advance(2);
    p.tick();  // off a terminal, the first line comes after 5 s
    EXPECT_EQ(out.str(), "");
    c.now = 5.0;
    p.tick();
    EXPECT_EQ(out.str(), "reference: 20% (2 of 10 rows), 5 s spent, about 20 s left\n");
    c.now = 8.0;
    p.advance();
    p.tick();  // within 5 s of the last line: nothing
    const std::string so_far = out.str();
    EXPECT_EQ(std::count(so_far.begin(), so_far.end(), '\n'), 1) << so_far;
    c.now = 10.4;
    p.advance(2);
    p.note("row 5");
    p.tick();
    EXPECT_TRUE(contains(out.str(), "reference: 50% (5 of 10 rows), 10 s spent, about 10 s left; row 5\n")) << out.str();
    c.now = 15.0;
    p.advance(5);
    p.finish();
    EXPECT_TRUE(contains(out.str(), "reference: done, 10 rows in 15 s\n")) << out.str();
    EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

TEST(Progress, LiveLineRedrawnInPlaceOnATerminal) {
    Clocked c;
    std::ostringstream out;
    Progress p("bench", 4, "points", c.options(ProgressMode::Auto, true), out);
    c.now = 1.5;
    p.advance();
    p.tick();
    c.now = 1.6;
    p.tick();  // within 0.2 s: not redrawn
    c.now = 2.0;
    p.advance();
    p.tick();
    EXPECT_EQ(out.str(), "\rbench: 25% (1 of 4 points), 2 s spent, about 5 s left\x1b[K"
                         "\rbench: 50% (2 of 4 points), 2 s spent, about 2 s left\x1b[K");
    c.now = 4.0;
    p.advance(2);
    p.finish();
    EXPECT_TRUE(contains(out.str(), "\rbench: done, 4 points in 4 s\x1b[K\n")) << out.str();
}

TEST(Progress, LiveLineFitsTheTerminal) {
    Clocked c;
    std::ostringstream out;
    ProgressOptions o = c.options(ProgressMode::Always, true);
    o.width = 40;
    Progress p("bench", 4, "points", o, out);
    p.note(std::string(100, 'x'));
    c.now = 0.5;
    p.tick();
    const std::string line = out.str().substr(1, out.str().find('\x1b') - 1);
    EXPECT_LE(line.size(), 39u) << line;
    EXPECT_TRUE(contains(line, "...")) << line;
}

TEST(Progress, FailedWorkErasesTheLiveLineAndSaysNoMore) {
    Clocked c;
    std::ostringstream out;
    {
        Progress p("render", 2, "tiles", c.options(ProgressMode::Auto, true), out);
        c.now = 3.0;
        p.advance();
        p.tick();
    }  // no finish(): the work failed
    EXPECT_TRUE(out.str().ends_with("\r\x1b[K")) << out.str();
    EXPECT_FALSE(contains(out.str(), "done"));
}

TEST(Progress, ForcedAndQuiet) {
    Clocked c;
    std::ostringstream forced, quiet;
    {
        Progress p("sheet", 1, "frames", c.options(ProgressMode::Always, false), forced);
        Progress q("sheet", 1, "frames", c.options(ProgressMode::Never, true), quiet);
        c.now = 30.0;
        p.tick();
        q.tick();
        p.advance();
        q.advance();
        p.finish();
        q.finish();
    }
    EXPECT_EQ(forced.str(), "sheet: 0% (0 of 1 frame), 30 s spent\nsheet: done, 1 frame in 30 s\n");
    EXPECT_EQ(quiet.str(), "");
}

TEST(Progress, DurationText) {
    EXPECT_EQ(whitted::duration_text(0.4), "0 s");
    EXPECT_EQ(whitted::duration_text(59.4), "59 s");
    EXPECT_EQ(whitted::duration_text(200), "3 min 20 s");
    EXPECT_EQ(whitted::duration_text(3900), "1 h 5 min");
}

// The subcommands: results on stdout, progress on stderr only when forced
// (a short job in a test, with stderr not a terminal, says nothing).
TEST(ProgressCli, RenderAndReferenceQuietByDefaultAndForcedWithProgress) {
    whitted::test::TempDir dir;
    const std::string seed = std::string(WHITTED_SOURCE_DIR) + "/scenes/seed.json";
    for (const char* command : {"render", "reference"}) {
        const std::vector<std::string> base = {command, seed, "--width", "16", "--height", "12", "--json", "-o", (dir / "f.png").string()};
        const auto plain = whitted::test::whitted(base);
        ASSERT_EQ(plain.status, 0) << plain.err;
        EXPECT_EQ(plain.err, "") << command;
        auto args = base;
        args.push_back("--progress");
        const auto forced = whitted::test::whitted(args);
        ASSERT_EQ(forced.status, 0) << forced.err;
        EXPECT_TRUE(contains(forced.err, std::string(command) + ": done, ")) << forced.err;
        EXPECT_TRUE(nlohmann::json::accept(forced.out)) << "stdout holds the result alone: " << forced.out;
        args.back() = "--quiet";
        const auto quiet = whitted::test::whitted(args);
        EXPECT_EQ(quiet.err, "") << command;
    }
}

TEST(ProgressCli, SheetSaysItsFramesOnStderrAndOnlyTheFileOnStdout) {
    whitted::test::TempDir dir;
    const std::string seed = std::string(WHITTED_SOURCE_DIR) + "/scenes/seed.json";
    const auto r = whitted::test::whitted({"sheet", seed, "--width", "16", "--height", "12", "--depths", "0,1", "--final-aa", "1",
                                           "--progress", "-o", (dir / "s.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "sheet: done, 2 frames in ")) << r.err;
    EXPECT_FALSE(contains(r.out, "rendered")) << r.out;
    EXPECT_TRUE(contains(r.out, "wrote:")) << r.out;
}

}  // namespace

namespace {

TEST(ProgressCli, StressAndBenchCountTheirCasesAndPoints) {
    whitted::test::TempDir dir;
    const auto stress = whitted::test::whitted({"stress", "--case", "scale-1", "--progress"});
    ASSERT_EQ(stress.status, 0) << stress.err;
    EXPECT_TRUE(contains(stress.err, "stress: done, 1 case in ")) << stress.err;
    EXPECT_TRUE(contains(stress.out, "scale-1")) << stress.out;
    const std::string seed = std::string(WHITTED_SOURCE_DIR) + "/scenes/seed.json";
    const auto bench = whitted::test::whitted({"bench", seed, "--depths", "0,1", "--aa", "1", "--min-weights", "0", "--specialize", "on",
                                               "--width", "8", "--height", "6", "--frames", "1", "--warmup", "0", "--progress"});
    ASSERT_EQ(bench.status, 0) << bench.err;
    EXPECT_TRUE(contains(bench.err, "bench: done, 2 points in ")) << bench.err;
    EXPECT_FALSE(contains(bench.out, "bench: ")) << bench.out;
    const auto quiet = whitted::test::whitted({"stress", "--case", "scale-1", "--quiet"});
    EXPECT_EQ(quiet.err, "");
}

// Issue 24: a sweep of more than 100 points says its size and estimated time
// before its first frame (the test stops it with SIGINT after a few seconds); a
// smaller one says nothing of the kind; --quiet says nothing.
TEST(ProgressCli, BenchAnnouncesALargeSweepBeforeItStarts) {
    whitted::test::TempDir dir;
    const std::string seed = std::string(WHITTED_SOURCE_DIR) + "/scenes/seed.json";
    const std::string bench = whitted::test::quote(WHITTED_BINARY) + " bench " + whitted::test::quote(seed) +
                              " --depths 0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16 --aa 1,2,3 --min-weights 1/255 --width 8 --height 6 --out " +
                              whitted::test::quote((dir / "b").string());
    const auto big = whitted::test::run_shell("timeout -s INT 8 " + bench);
    // 17 x 3 x 2 = 102 points: announced, then stopped by the signal (or done).
    EXPECT_TRUE(contains(big.err, "whitted: bench: 102 points (3 aa x 17 depths x 2 programs), about ")) << big.err;
    EXPECT_TRUE(contains(big.err, " by a first estimate; fewer --depths, --aa, --min-weights or scenes make it shorter")) << big.err;
    const auto quiet = whitted::test::run_shell("timeout -s INT 3 " + bench + " --quiet");
    EXPECT_FALSE(contains(quiet.err, "points (")) << quiet.err;
    const auto small = whitted::test::whitted({"bench", seed, "--depths", "0,1", "--aa", "1", "--min-weights", "0", "--specialize", "on",
                                               "--width", "8", "--height", "6", "--frames", "1", "--warmup", "0"});
    ASSERT_EQ(small.status, 0) << small.err;
    EXPECT_FALSE(contains(small.err, "points (")) << small.err;
}

}  // namespace
