// `whitted bench`: the Pareto function on hand-made points, the list parsing,
// a tiny sweep through the built executable whose numbers must be sane
// (never a wall-clock threshold), and bad input (status, message, no files).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "core/error.hpp"
#include "temp_dir.hpp"
#include "test_files.hpp"

namespace whitted::test {
namespace {

namespace fs = std::filesystem;

struct CommandResult {
    int status = -1;
    std::string out, err;
};

CommandResult whitted(const std::vector<std::string>& args) {
    TempDir capture("whitted-bench-capture");
    std::string cmd = quote(WHITTED_BINARY);
    for (const auto& a : args) cmd += " " + quote(a);
    cmd += " >" + quote((capture / "out").string()) + " 2>" + quote((capture / "err").string()) + " </dev/null";
    const int raw = std::system(cmd.c_str());
    CommandResult r;
    r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_file(capture / "out");
    r.err = read_file(capture / "err");
    return r;
}

std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
    std::istringstream in(read_file(file));
    std::string line;
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
    auto split = [](const std::string& s) {
        std::vector<std::string> f;
        std::string item;
        std::istringstream ss(s);
        while (std::getline(ss, item, ',')) f.push_back(item);
        if (!s.empty() && s.back() == ',') f.emplace_back();  // the empty failure column
        return f;
    };
    std::getline(in, line);
    header = split(line);
    while (std::getline(in, line)) {
        const auto fields = split(line);
        EXPECT_EQ(fields.size(), header.size()) << line;
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < std::min(fields.size(), header.size()); ++i) row[header[i]] = fields[i];
        rows.push_back(row);
    }
    return rows;
}

TEST(Pareto, KeepsExactlyTheUndominatedPoints) {
    // (time, error): 1 and 3 are dominated, 0, 2, 4 trade speed for error.
    const std::vector<std::pair<double, double>> pts = {{1, 10}, {2, 10}, {3, 1}, {4, 2}, {10, 0}};
    EXPECT_EQ(bench::pareto_front(pts), (std::vector<std::size_t>{0, 2, 4}));
    // Equal points do not dominate each other; a point equal in one
    // coordinate and better in the other does.
    EXPECT_EQ(bench::pareto_front({{1, 1}, {1, 1}, {1, 2}, {2, 1}}), (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(bench::pareto_front({}), std::vector<std::size_t>{});
    EXPECT_EQ(bench::pareto_front({{5, 5}}), std::vector<std::size_t>{0});
}

TEST(Pareto, MarksEachSceneAndSizeOnItsOwn) {
    std::vector<bench::Point> pts(4);
    pts[0].scene = "a", pts[0].frame_ms = 1, pts[0].mean_error_8bit = 1;
    pts[1].scene = "a", pts[1].frame_ms = 2, pts[1].mean_error_8bit = 2;  // dominated by 0
    pts[2].scene = "b", pts[2].frame_ms = 9, pts[2].mean_error_8bit = 9;  // alone in its scene
    pts[3].scene = "a", pts[3].frame_ms = 0.5, pts[3].mean_error_8bit = 0, pts[3].failure = "too big";
    bench::mark_pareto(pts);
    EXPECT_TRUE(pts[0].pareto);
    EXPECT_FALSE(pts[1].pareto);
    EXPECT_TRUE(pts[2].pareto);
    EXPECT_FALSE(pts[3].pareto) << "a failed point is on no front";
}

TEST(BenchLists, ParseAndReject) {
    EXPECT_EQ(bench::parse_int_list("--depths", "4, 0,2,2", 0, 64), (std::vector<int>{0, 2, 4}));
    const auto w = bench::parse_number_list("--min-weights", "0,1/255,0.5", 0, 1);
    ASSERT_EQ(w.size(), 3u);
    EXPECT_DOUBLE_EQ(w[1], 1.0 / 255);
    EXPECT_EQ(bench::parse_on_off_list("--specialize", "off,on"), (std::vector<bool>{false, true}));
    for (const char* bad : {"", "1,", ",1", "1,,2", "x", "1.5", "65"}) {
        try {
            bench::parse_int_list("--depths", bad, 0, 64);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ExitCode::Usage);
            EXPECT_NE(std::string(e.what()).find("--depths"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("e.g."), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(bench::parse_number_list("--min-weights", "1/0", 0, 1), Error);
    EXPECT_THROW(bench::parse_number_list("--min-weights", "2", 0, 1), Error);
    EXPECT_THROW(bench::parse_on_off_list("--specialize", "yes"), Error);
    EXPECT_THROW(bench::parse_size_list("--sizes", "64x"), Error);
}

TEST(BenchCli, TinySweepIsSane) {
    TempDir dir("whitted-bench");
    const fs::path out = dir / "out";
    const CommandResult r = whitted({"bench", "scenes/seed.json", "--width", "48", "--height", "36", "--depths", "0,1,2,16", "--aa", "1",
                           "--min-weights", "0", "--specialize", "on", "--frames", "2", "--warmup", "0", "--out", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Pareto front"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(out / "bench.csv"));
    ASSERT_TRUE(fs::exists(out / "bench.json"));
    ASSERT_TRUE(fs::exists(out / "bench.svg"));
    EXPECT_NE(read_file(out / "bench.svg").find("<polyline"), std::string::npos) << "the front is drawn";

    const auto csv = read_csv(out / "bench.csv");
    const auto json = nlohmann::json::parse(read_file(out / "bench.json"));
    const auto& points = json.at("points");
    ASSERT_EQ(csv.size(), 4u);
    ASSERT_EQ(points.size(), csv.size());
    int on_front = 0;
    for (std::size_t i = 0; i < csv.size(); ++i) {
        const auto& p = points[i];
        EXPECT_EQ(csv[i].at("depth"), std::to_string(p.at("depth").get<int>()));
        EXPECT_NEAR(std::stod(csv[i].at("frame_ms")), p.at("frame_ms").get<double>(), 1e-6 * p.at("frame_ms").get<double>());
        EXPECT_NEAR(std::stod(csv[i].at("mean_error_8bit")), p.at("mean_error_8bit").get<double>(), 1e-6);
        EXPECT_EQ(csv[i].at("pareto") == "1", p.at("pareto").get<bool>());
        EXPECT_EQ(p.at("width"), 48);
        EXPECT_FALSE(p.contains("failure")) << p.dump();
        EXPECT_EQ(p.at("frames_ms").size(), 2u);
        for (double ms : p.at("frames_ms")) EXPECT_GT(ms, 0.0);
        EXPECT_GT(p.at("frame_ms").get<double>(), 0.0);
        EXPECT_GT(p.at("rays_per_second").get<double>(), 0.0);
        EXPECT_GE(p.at("rays").get<std::uint64_t>(), 48u * 36u) << "at least the primary rays";
        on_front += p.at("pareto").get<bool>();
    }
    // Points come in the order of --depths: the error never grows with depth
    // (a little float noise allowed), and depth 16 is the converged image.
    for (std::size_t i = 1; i < points.size(); ++i)
        EXPECT_LE(points[i].at("mean_error_8bit").get<double>(), points[i - 1].at("mean_error_8bit").get<double>() + 0.01);
    EXPECT_GT(points[0].at("mean_error_8bit").get<double>(), 1.0) << "depth 0 misses every reflection";
    EXPECT_LT(points[3].at("mean_error_8bit").get<double>(), 0.1);
    EXPECT_LT(points[3].at("over_2").get<double>(), 0.02);
    // --from redraws the same files from the JSON without measuring.
    const fs::path again = dir / "again";
    const CommandResult redraw = whitted({"bench", "--from", (out / "bench.json").string(), "--out", again.string()});
    ASSERT_EQ(redraw.status, 0) << redraw.err;
    EXPECT_EQ(read_file(again / "bench.csv"), read_file(out / "bench.csv"));
    EXPECT_EQ(read_file(again / "bench.svg"), read_file(out / "bench.svg"));
    // The front is non-empty and no point dominates one on it.
    EXPECT_GT(on_front, 0);
    for (const auto& f : points) {
        if (!f.at("pareto").get<bool>()) continue;
        for (const auto& q : points) {
            const double ft = f.at("frame_ms"), fe = f.at("mean_error_8bit"), qt = q.at("frame_ms"), qe = q.at("mean_error_8bit");
            EXPECT_FALSE(qt <= ft && qe <= fe && (qt < ft || qe < fe)) << q.dump() << " dominates " << f.dump();
        }
    }
}

TEST(BenchCli, BadInputNamesTheOptionAndWritesNothing) {
    TempDir dir("whitted-bench");
    const fs::path out = dir / "out";
    struct Case {
        std::vector<std::string> args;
        int status;
        std::string says;
    };
    const std::vector<Case> cases = {
        {{"--depths", "0,x"}, 2, "--depths: 'x' is not an integer"},
        {{"--aa", "0"}, 2, "--aa: 0 is out of range"},
        {{"--min-weights", "1/0"}, 2, "--min-weights"},
        {{"--specialize", "maybe"}, 2, "--specialize: 'maybe' is neither on nor off"},
        {{"--sizes", "64by48"}, 2, "--sizes"},
        {{"--spheres", "0"}, 2, "--spheres"},
        {{"scenes/no-such-scene.json"}, 1, "scenes/no-such-scene.json: no such scene file"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = {"bench"};
        if (c.args[0].rfind("--", 0) == 0) args.push_back("scenes/seed.json");
        args.insert(args.end(), c.args.begin(), c.args.end());
        args.insert(args.end(), {"--out", out.string()});
        const CommandResult r = whitted(args);
        EXPECT_EQ(r.status, c.status) << c.args[0] << ": " << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("e.g."), std::string::npos) << "the message shows a fix: " << r.err;
        EXPECT_FALSE(fs::exists(out)) << "nothing written for " << c.args[0];
    }
}

}  // namespace
}  // namespace whitted::test
