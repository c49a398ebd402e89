// The stress suite has teeth: the textbook numerics (--naive: naive
// quadratic, fixed epsilon, world coordinates) fail the cases built to catch
// them, where the robust shader passes every case.
#include <cstdio>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

nlohmann::json run_suite(const std::string& flags) {
    std::string cmd = std::string(WHITTED_BINARY) + " stress --json " + flags;
    FILE* p = ::popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    ::pclose(p);
    return nlohmann::json::parse(out);
}

TEST(StressTeeth, NaiveNumericsFailWhereTheRobustShaderPasses) {
    // The cases where float32 textbook code is known to break (scale and translation: docs/accuracy.md, the stress suite),
    // and the shell's rim, where an offset bigger than the hit point's error
    // traps grazing rays by total internal reflection.
    const std::set<std::string> must_fail = {"scale-1e-3", "scale-1e3",  "translate-1e4", "translate-1e5",
                                             "tiny-sphere", "far-sphere", "ground-sphere", "shell-rim"};
    std::string cases;
    for (const auto& c : must_fail) cases += " --case " + c;
    nlohmann::json naive = run_suite("--naive" + cases);
    nlohmann::json robust = run_suite(cases);
    ASSERT_EQ(naive["cases"].size(), must_fail.size());
    EXPECT_TRUE(naive["naive"].get<bool>());
    EXPECT_FALSE(naive["pass"].get<bool>());
    EXPECT_TRUE(robust["pass"].get<bool>());
    for (std::size_t i = 0; i < must_fail.size(); ++i) {
        const auto& n = naive["cases"][i];
        const auto& r = robust["cases"][i];
        ASSERT_EQ(n["case"], r["case"]);
        EXPECT_FALSE(n["pass"].get<bool>()) << n["case"] << ": the naive shader passed";
        EXPECT_TRUE(r["pass"].get<bool>()) << r["case"] << ": the robust shader failed";
        // Not a marginal miss: at least 5x the bound (measured: 5x to 1000x).
        EXPECT_GT(n["measured"].get<double>(), 5 * n["bound"].get<double>()) << n["case"];
    }
}

}  // namespace
