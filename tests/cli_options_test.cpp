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
                              "--height", "6", "--frames", "3"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--frames: ")) << r.err;
    EXPECT_TRUE(contains(r.err, "--screenshot")) << r.err;
    const Result only = whitted({"view", kSeed, "--course-only", "tir", "--frames", "2"});
    EXPECT_TRUE(contains(only.err, "--frames: ")) << only.err;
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
                      Refusal{"view_frames_alone", {"view", "SEED", "--frames", "3"}, "--frames", "--screenshot"},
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

}  // namespace
