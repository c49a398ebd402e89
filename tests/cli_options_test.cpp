// The scene options mean the same in every subcommand that takes a scene
// (one definition, app/cli/scene_flags.cpp): --min-weight takes the
// fractions bench's --min-weights takes and refuses the same bad ones;
// options that make no sense for a subcommand are refused with a reason,
// never ignored; every parser error has the "whitted: " prefix.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_whitted.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using whitted::test::contains;
using whitted::test::Result;
using whitted::test::TempDir;
using whitted::test::whitted;

const std::string kSeed = (fs::path(WHITTED_SOURCE_DIR) / "scenes" / "seed.json").string();

// Every line of stderr is one message in the project's style.
void expect_one_style(const Result& r) {
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.rfind("whitted: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const char* cli11 : {"The following", "Could not convert", "required INT missing"})
        EXPECT_FALSE(contains(r.err, cli11)) << r.err;
}

// The subcommands that take a scene, each with what it needs besides the
// scene option under test; none gets to draw anything with a bad option.
std::vector<std::vector<std::string>> scene_commands(const fs::path& out) {
    return {
        {"render", kSeed, "-o", (out / "r.png").string()},
        {"reference", kSeed, "-o", (out / "ref.png").string()},
        {"sheet", kSeed, "-o", (out / "s.png").string()},
        {"explain", kSeed, "--pixel", "1,1"},
        {"view", kSeed},
    };
}

class BadFraction : public ::testing::TestWithParam<const char*> {};

TEST_P(BadFraction, RefusedByEverySubcommandAsByBench) {
    TempDir dir;
    for (auto args : scene_commands(dir.path())) {
        args.push_back(std::string("--min-weight=") + GetParam());
        const Result r = whitted(args);
        EXPECT_EQ(r.status, 2) << args[0] << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "--min-weight: ")) << args[0] << ": " << r.err;
        expect_one_style(r);
    }
    const Result b = whitted({"bench", kSeed, "--min-weights", GetParam(), "--out", (dir / "b").string()});
    EXPECT_EQ(b.status, 2) << b.err;
    EXPECT_TRUE(contains(b.err, "--min-weights: ")) << b.err;
    EXPECT_TRUE(fs::is_empty(dir.path())) << "a refused command wrote a file";
}

INSTANTIATE_TEST_SUITE_P(Cli, BadFraction, ::testing::Values("1/0", "0/0", "-1/255", "1/", "/255", "nan", "inf", "1/2/3", "2", "2/1", "x"),
                         [](const auto& p) {
                             std::string n;
                             for (const char* c = p.param; *c; ++c) n += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
                             return "v" + n;
                         });

double json_min_weight(const Result& r) { return nlohmann::json::parse(r.out).at("min_weight").get<double>(); }

TEST(Cli, FractionMeansTheSameInRenderReferenceAndExplain) {
    TempDir dir;
    const std::vector<std::string> size = {"--width", "8", "--height", "6", "--depth", "2", "--json", "--min-weight", "1/255"};
    auto with = [&](std::vector<std::string> a) {
        a.insert(a.end(), size.begin(), size.end());
        return a;
    };
    const Result render = whitted(with({"render", kSeed, "-o", (dir / "r.png").string()}));
    const Result reference = whitted(with({"reference", kSeed, "-o", (dir / "ref.png").string()}));
    const Result explain = whitted(with({"explain", kSeed, "--pixel", "1,1"}));
    for (const Result* r : {&render, &reference, &explain}) {
        ASSERT_EQ(r->status, 0) << r->err;
        EXPECT_EQ(json_min_weight(*r), 1.0 / 255.0) << r->out;
    }
}

TEST(Cli, ViewTakesEverySceneOption) {
    // Parsed (the error is about --frames, checked after parsing) without a window.
    const Result r = whitted({"view", kSeed, "--min-weight", "1/255", "--model", "course", "--depth", "3", "--aa", "2", "--width", "8",
                              "--height", "6", "--passes", "3"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--passes: ")) << r.err;
    EXPECT_TRUE(contains(r.err, "--screenshot")) << r.err;
    const Result only = whitted({"view", kSeed, "--course-only", "tir", "--passes", "2"});
    EXPECT_TRUE(contains(only.err, "--passes: ")) << only.err;
}

struct Refusal {
    const char* name;
    std::vector<std::string> args;
    const char* flag;    // the message starts with it
    const char* reason;  // and says this
};
void PrintTo(const Refusal& c, std::ostream* os) { *os << c.name; }

class Refused : public ::testing::TestWithParam<Refusal> {};

TEST_P(Refused, WithItsReason) {
    TempDir dir;
    std::vector<std::string> args;
    for (const auto& a : GetParam().args) args.push_back(a == "SEED" ? kSeed : a == "OUT" ? (dir / "out.png").string() : a);
    const Result r = whitted(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, std::string("whitted: ") + GetParam().flag + ": ")) << r.err;
    EXPECT_TRUE(contains(r.err, GetParam().reason)) << r.err;
    expect_one_style(r);
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

INSTANTIATE_TEST_SUITE_P(
    Cli, Refused,
    ::testing::Values(Refusal{"sheet_depth", {"sheet", "SEED", "-o", "OUT", "--depth", "3"}, "--depth", "--depths"},
                      Refusal{"view_passes_alone", {"view", "SEED", "--passes", "3"}, "--passes", "--screenshot"},
                      // Issue 24: every option of the vocabulary a subcommand does not take, refused with the reason.
                      Refusal{"check_depth", {"check", "3", "SEED", "--depth", "2"}, "--depth", "the exercise fixes"},
                      Refusal{"grade_aa", {"grade", "SEED", "--aa", "2"}, "--aa", "the exercise fixes"},
                      Refusal{"stress_width", {"stress", "--width", "8"}, "--width", "each stress case fixes"},
                      Refusal{"check_output", {"check", "3", "SEED", "-o", "OUT"}, "-o", "give --out DIR"},
                      Refusal{"bench_output", {"bench", "SEED", "--output", "OUT"}, "--output", "give --out DIR"},
                      Refusal{"render_out", {"render", "SEED", "--out", "OUT"}, "--out", "give -o FILE"},
                      Refusal{"render_frames", {"render", "SEED", "-o", "OUT", "--frames", "3"}, "--frames", "view --passes"},
                      Refusal{"grade_frames", {"grade", "SEED", "--frames", "3"}, "--frames", "view --passes"},
                      Refusal{"compare_output", {"compare", "SEED", "SEED", "-o", "OUT"}, "-o", "give --diff FILE"},
                      Refusal{"view_output", {"view", "SEED", "-o", "OUT"}, "-o", "--screenshot FILE"},
                      Refusal{"explain_out", {"explain", "SEED", "--pixel", "1,1", "--out", "OUT"}, "--out", "redirect it"},
                      Refusal{"exercise_out", {"exercise", "3", "--out", "OUT"}, "--out", "whitted exercise N DIR"},
                      Refusal{"serve_output", {"serve", "--output", "OUT"}, "--output", "give --class DIR"},
                      Refusal{"exercise_json", {"exercise", "3", "OUT", "--json"}, "--json", "it is an option of render"},
                      Refusal{"compare_timeout", {"compare", "SEED", "SEED", "--timeout", "3"}, "--timeout", "only render, reference"},
                      Refusal{"stress_class", {"stress", "--class", "x"}, "--class", "it is an option of serve, not of stress"},
                      Refusal{"view_backend", {"view", "SEED", "--backend", "egl"}, "--backend", "window"},
                      Refusal{"reference_backend", {"reference", "SEED", "-o", "OUT", "--backend", "egl"}, "--backend", "no GL"},
                      Refusal{"explain_backend", {"explain", "SEED", "--pixel", "1,1", "--backend", "osmesa"}, "--backend", "no GL"},
                      Refusal{"bench_depth", {"bench", "SEED", "--depth", "3"}, "--depth", "--depths"},
                      Refusal{"bench_min_weight", {"bench", "SEED", "--min-weight", "1/255"}, "--min-weight", "--min-weights"},
                      Refusal{"bench_from_with_depths", {"bench", "--from", "OUT", "--depths", "3"}, "--from", "--depths has no effect"},
                      Refusal{"bench_from_with_scene", {"bench", "--from", "OUT", "SEED"}, "--from", "no effect"},
                      Refusal{"model_and_course_only", {"render", "SEED", "-o", "OUT", "--model", "course", "--course-only", "tir"}, "--model", "excludes"},
                      Refusal{"progress_and_quiet", {"render", "SEED", "-o", "OUT", "--progress", "--quiet"}, "--progress", "excludes"},
                      Refusal{"not_an_integer", {"render", "SEED", "-o", "OUT", "--depth", "deep"}, "--depth", "'deep' is not an integer"},
                      Refusal{"no_value", {"render", "SEED", "-o", "OUT", "--aa"}, "--aa", "needs a value"},
                      Refusal{"course_only_bad", {"sheet", "SEED", "-o", "OUT", "--course-only", "shadow,fog"}, "--course-only", "fog"}),
    [](const ::testing::TestParamInfo<Refusal>& p) { return std::string(p.param.name); });

TEST(Cli, UnknownOptionInTheProjectsStyle) {
    const Result r = whitted({"render", kSeed, "-o", "x.png", "--bogus"});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "--bogus")) << r.err;
    expect_one_style(r);
}

TEST(Cli, CourseOnlyMeansTheSameInReferenceAndExplain) {
    TempDir dir;
    const Result ref = whitted({"reference", kSeed, "--width", "8", "--height", "6", "--course-only", "index,tir", "--json", "-o",
                                (dir / "r.png").string()});
    ASSERT_EQ(ref.status, 0) << ref.err;
    EXPECT_EQ(nlohmann::json::parse(ref.out).at("model"), "course") << ref.out;
    const Result ex = whitted({"explain", kSeed, "--width", "8", "--height", "6", "--course-only", "index,tir", "--pixel", "4,3"});
    ASSERT_EQ(ex.status, 0) << ex.err;
    EXPECT_TRUE(contains(ex.out, "model course (index, tir)")) << ex.out;
}

// Issue 24: the old spellings work, and say once that they are deprecated.
TEST(Cli, OldSpellingsWorkAndSayTheyAreDeprecated) {
    TempDir dir;
    const Result r = whitted({"stress", "--case", "nonexistent-case", "--images", (dir / "imgs").string()});
    EXPECT_EQ(r.status, 2) << r.err;  // the case is unknown: the alias itself was taken
    EXPECT_EQ(r.err.rfind("whitted: note: stress --images is deprecated; give --out (the same meaning)\n", 0), 0u) << r.err;
    const Result v = whitted({"view", kSeed, "--frames", "3"});
    EXPECT_EQ(v.status, 2) << v.err;
    EXPECT_TRUE(contains(v.err, "whitted: note: view --frames is deprecated; give --passes")) << v.err;
    EXPECT_TRUE(contains(v.err, "whitted: --frames: counts the passes before --screenshot")) << v.err;
    const Result both = whitted({"stress", "--images", "a", "--out", "b"});
    EXPECT_EQ(both.status, 2) << both.err;
    EXPECT_TRUE(contains(both.err, "excludes")) << both.err;
}

// Issue 24: --timeout has one range and one meaning of 0 in every subcommand that takes it.
TEST(Cli, TimeoutHasOneRangeAndZeroMeansNoLimit) {
    TempDir dir;
    for (const auto& cmd : std::vector<std::vector<std::string>>{{"render", kSeed, "-o", (dir / "r.png").string()},
                                                                {"reference", kSeed, "-o", (dir / "f.png").string()},
                                                                {"check", "3", kSeed},
                                                                {"grade", dir.path().string()},
                                                                {"serve"}}) {
        for (const char* bad : {"-1", "1e10", "nan"}) {
            auto args = cmd;
            args.insert(args.end(), {"--timeout", bad});
            const Result r = whitted(args);
            EXPECT_EQ(r.status, 2) << cmd[0] << " --timeout " << bad << ": " << r.err;
            EXPECT_TRUE(contains(r.err, "--timeout")) << r.err;
        }
        const Result help = whitted({cmd[0], "--help"});
        EXPECT_TRUE(contains(help.out, "(0 to 1e9 seconds, 0: no limit; default ")) << cmd[0] << ": " << help.out;
    }
    // 0 is no limit: a render finishes.
    const Result r = whitted({"render", kSeed, "--width", "8", "--height", "6", "--timeout", "0", "-o", (dir / "r.png").string()});
    EXPECT_EQ(r.status, 0) << r.err;
}

// Issue 24: the help and docs/cli.md's generated section come from the same registrations.
TEST(Cli, TheReferenceListsEveryOptionOfTheHelp) {
    const Result ref = whitted({"cli-reference"});
    ASSERT_EQ(ref.status, 0) << ref.err;
    const Result help = whitted({"check", "--help"});
    for (const char* option : {"--out", "--timeout", "--include-root", "--list"}) {
        EXPECT_TRUE(contains(help.out, option)) << help.out;
        EXPECT_TRUE(contains(ref.out, std::string("| `") + option + "` |")) << option;
    }
    EXPECT_TRUE(contains(ref.out, "- `--depth`: the checker renders each view")) << ref.out;
    EXPECT_TRUE(contains(ref.out, "| `--images` | | deprecated: the old name of `--out` |")) << ref.out;
    // Not a user's subcommand: not in the help.
    EXPECT_FALSE(contains(whitted({"--help"}).out, "cli-reference"));
}

// compare without a threshold passes unless NaN or infinity: it says so, and
// names the accuracy goal; with one it says the plain verdict.
TEST(Cli, CompareWithoutAThresholdSaysWhatItsPassMeans) {
    TempDir dir;
    const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
    ASSERT_EQ(whitted({"render", kSeed, "-o", a, "--width", "32", "--height", "24"}).status, 0);
    ASSERT_EQ(whitted({"render", kSeed, "-o", b, "--width", "32", "--height", "24", "--depth", "0"}).status, 0);
    const Result plain = whitted({"compare", a, b});
    EXPECT_EQ(plain.status, 0) << plain.err;
    EXPECT_TRUE(contains(plain.out, "result:        pass (no threshold given but NaN and infinity: --max-outside 0.001 is the accuracy goal)"))
        << plain.out;
    const Result gated = whitted({"compare", a, b, "--max-outside", "1"});
    EXPECT_EQ(gated.status, 0) << gated.err;
    EXPECT_TRUE(contains(gated.out, "result:        pass\n")) << gated.out;
    const Result failed = whitted({"compare", a, b, "--max-outside", "0"});
    EXPECT_EQ(failed.status, 1) << failed.out;
    EXPECT_TRUE(contains(failed.out, "result:        FAIL\n")) << failed.out;
}

}  // namespace
