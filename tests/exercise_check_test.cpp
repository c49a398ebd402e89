// The classroom (issue 6): every exercise's stub fails its check and its
// solution passes; every plausible wrong solution of
// tests/exercises/mistakes.json fails with a hint that points at the
// mistake; a shader that does not compile, never ends or writes NaN gets a
// clear message; `whitted sheet` lays out the frames `render` makes.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/image.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "run_whitted.hpp"
#include "temp_dir.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using whitted::test::contains;
using whitted::test::read_file;
using whitted::test::Result;
using whitted::test::TempDir;
using whitted::test::whitted;

const fs::path kSource = WHITTED_SOURCE_DIR;
// The shaders under test: WHITTED_SHADER_DIR's when it is set, as `whitted`
// finds them (scripts/mutate-shaders.py points it at a mutated copy, whose
// exercises must include that copy's tracer), else the source tree's.
const fs::path kShaders = [] {
    const char* dir = std::getenv("WHITTED_SHADER_DIR");
    return dir && *dir ? fs::path(dir) : kSource / "shaders";
}();
const fs::path kExercises = kShaders / "exercises";

json read_json(const fs::path& p) { return json::parse(read_file(p), nullptr, true, /*ignore_comments=*/true); }

struct ExerciseFiles {
    int number;
    std::string id;  // "03-shadows"
    std::size_t views;
};

void PrintTo(const ExerciseFiles& e, std::ostream* os) { *os << e.id; }

std::vector<ExerciseFiles> exercises() {
    std::vector<ExerciseFiles> out;
    const json manifest = read_json(kExercises / "exercises.json");
    for (const auto& e : manifest["exercises"]) {
        char id[64];
        std::snprintf(id, sizeof id, "%02d-%s", e["number"].get<int>(), e["name"].get<std::string>().c_str());
        out.push_back({e["number"].get<int>(), id, e["views"].size()});
    }
    return out;
}

// A check run in its own directory (its images land there).
Result check(const TempDir& dir, const std::vector<std::string>& args) {
    std::vector<std::string> all{"check"};
    all.insert(all.end(), args.begin(), args.end());
    all.push_back("--out");
    all.push_back((dir / "out").string());
    return whitted(all);
}

// ---- stubs and solutions ----

class Exercise : public ::testing::TestWithParam<ExerciseFiles> {};

TEST_P(Exercise, StubCompilesRunsAndFailsEveryView) {
    const auto& e = GetParam();
    TempDir dir;
    const Result r = check(dir, {std::to_string(e.number), (kExercises / (e.id + ".glsl")).string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_FALSE(contains(r.out, "does not compile")) << r.out;
    const auto fails = static_cast<std::size_t>(std::count(r.out.begin(), r.out.end(), '\n'));
    EXPECT_TRUE(contains(r.out, std::to_string(e.views) + " of " + std::to_string(e.views) + " views fail")) << r.out;
    EXPECT_TRUE(contains(r.out, "hint: ")) << r.out;
    EXPECT_GT(fails, e.views);
}

TEST_P(Exercise, SolutionPassesAndWritesTheImages) {
    whitted::Inputs inputs;
    const auto& e = GetParam();
    TempDir dir;
    const Result r = check(dir, {e.id, (kExercises / "solutions" / (e.id + ".glsl")).string()});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "all " + std::to_string(e.views) + " views pass")) << r.out;
    EXPECT_FALSE(contains(r.out, "FAIL")) << r.out;
    // Each view's three images, the same size; the diff of a pass is (nearly) black.
    std::size_t diffs = 0;
    for (const auto& f : fs::directory_iterator(dir / "out")) {
        if (f.path().string().ends_with("-diff.png")) {
            ++diffs;
            const whitted::Image diff = whitted::read_image(f.path(), inputs);
            std::size_t lit = 0;
            for (float c : diff.rgb) lit += c > 0.0f;
            EXPECT_LE(lit, diff.rgb.size() / 1000) << f.path();
        }
    }
    EXPECT_EQ(diffs, e.views);
}

// The reference solutions are the tracer's own stages: a file that brings
// them in instead of writing them (it only includes the tracer, or it
// defines the stub's WHITTED_OWN_ lines and #undefs them, or defines them
// after the #include) hands in no work of its own, and fails with a
// problem that says so, whatever its pictures.
TEST_P(Exercise, TheTracersOwnStagesAreNotTheStudents) {
    const auto& e = GetParam();
    TempDir dir;
    const std::string stub = read_file(kExercises / (e.id + ".glsl"));
    const std::regex define_re(R"(#define (WHITTED_OWN_[A-Z_]+))");
    std::vector<std::string> defines;
    for (auto it = std::sregex_iterator(stub.begin(), stub.end(), define_re); it != std::sregex_iterator(); ++it)
        defines.push_back((*it)[1].str());
    ASSERT_FALSE(defines.empty()) << e.id;
    const std::string headlight = e.number == 1 ? "#define WHITTED_HEADLIGHT\n" : "";  // exercise 1's pictures
    std::string defined = headlight, undefined, commented = headlight, spaced = headlight;
    for (const auto& d : defines) {
        defined += "#define " + d + "\n";
        undefined += "#undef " + d + "\n";
        commented += "/* #define " + d + " */\n";
        spaced += "  #  define\t" + d + "  // mine\n#   undef  " + d + "\n";
    }
    std::string marker = "whitted_library_" + defines[0].substr(std::string("WHITTED_OWN_").size());
    for (char& c : marker) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::string include = "#include \"whitted.frag.glsl\"\n";
    // Expected: the missing line, the tracer's stage held, or a macro that would rename a marker.
    enum class Says { Missing, Holds, Renamed };
    const std::vector<std::tuple<std::string, std::string, Says>> files = {
        {"only-the-include.glsl", headlight + include, Says::Missing},
        {"undefined.glsl", defined + undefined + include, Says::Holds},
        {"defined-after.glsl", headlight + include + defined, Says::Holds},
        {"void-after.glsl", defined + undefined + include + "#define void float\n", Says::Holds},
        {"in-a-comment.glsl", commented + include, Says::Missing},
        {"under-if-0.glsl", "#if 0\n" + defined + "#endif\n" + headlight + include, Says::Holds},
        {"spaced.glsl", spaced + include, Says::Holds},
        {"continued.glsl", defined + undefined + include + "// \\\n", Says::Holds},
        {"renamed-after.glsl", defined + undefined + include + "#define " + marker + " mine\n", Says::Renamed},
        {"renamed-before.glsl", "#define " + marker + " mine\n" + headlight + include, Says::Renamed},
        {"renamed-split.glsl", "#define whitted_\\\nlibrary" + marker.substr(15) + " mine\n" + headlight + include, Says::Renamed},
    };
    for (const auto& [name, text, says] : files) {
        const Result r = check(dir, {std::to_string(e.number), dir.write(name, text).string(), "--json"});
        EXPECT_EQ(r.status, 1) << name << "\n" << r.out << r.err;
        const json j = json::parse(r.out);
        EXPECT_EQ(j["failing"], "problem") << name;
        const std::string hint = j["first_hint"];
        bool said = false;
        if (says == Says::Missing)
            said = contains(hint, name + ": the line `#define " + defines[0] + "` of the exercise's file is missing");
        else if (says == Says::Holds)
            said = std::regex_search(hint, std::regex(name + ": your program holds the tracer's own stage of WHITTED_OWN_[A-Z_]+ "
                                                             "\\(shaders/lib/\\), not yours"));
        else
            said = std::regex_search(hint, std::regex(name + ":[0-9]+: the names whitted_library_\\.\\.\\. are the tracer's own"));
        EXPECT_TRUE(said) << name << ": " << hint;
        if (says != Says::Renamed) {
            EXPECT_TRUE(contains(hint, "#include line")) << hint;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Exercises, Exercise, ::testing::ValuesIn(exercises()),
                         [](const auto& p) { return "ex" + std::to_string(p.param.number); });

// ---- one include, one stage (issue 12, item 6) ----


// Every exercise file and every solution holds exactly one #include, the
// tracer's, after the student's code: the include order is written only in
// shaders/whitted.frag.glsl.
TEST(OneInclude, EveryExerciseAndSolutionIncludesOnlyTheTracerOnceAfterItsCode) {
    const std::regex include_re(R"(^\s*#\s*include\s*(.*)$)");
    std::size_t files = 0;
    for (const fs::path& dir : {kExercises, kExercises / "solutions"})
        for (const auto& entry : fs::directory_iterator(dir)) {
            if (entry.path().extension() != ".glsl") continue;
            ++files;
            const std::string text = read_file(entry.path());
            std::vector<std::string> includes;
            std::size_t last_include = 0, offset = 0;
            std::istringstream in(text);
            for (std::string line; std::getline(in, line); offset += line.size() + 1) {
                std::smatch m;
                if (std::regex_match(line, m, include_re)) {
                    includes.push_back(m[1].str());
                    last_include = offset;
                }
            }
            ASSERT_EQ(includes.size(), 1u) << entry.path() << " holds " << includes.size() << " #include lines";
            EXPECT_TRUE(std::regex_match(includes[0], std::regex(R"re("(\.\./\.\./)?whitted\.frag\.glsl")re"))) << entry.path() << ": " << includes[0];
            const auto end_of_code = text.find("end of your code");
            if (end_of_code != std::string::npos) {
                EXPECT_GT(last_include, end_of_code) << entry.path();
            }
        }
    EXPECT_EQ(files, 20u);  // 8 exercises, 12 solutions (exercise 4's three alternatives, exercise 7's header-bound one)
}

// The class's submissions, converted by scripts/one-include.py (only their
// include lines changed), are in the same form.
TEST(OneInclude, EverySubmissionIncludesOnlyTheTracerOnce) {
    const std::regex include_re(R"(^\s*#\s*include\s*(.*)$)");
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(kSource / "tests" / "exercises" / "submissions")) {
        if (entry.path().extension() != ".glsl") continue;
        ++files;
        std::istringstream in(read_file(entry.path()));
        std::vector<std::string> includes;
        for (std::string line; std::getline(in, line);) {
            std::smatch m;
            if (std::regex_match(line, m, include_re)) includes.push_back(m[1].str());
        }
        ASSERT_EQ(includes.size(), 1u) << entry.path();
        EXPECT_EQ(includes[0], "\"whitted.frag.glsl\"") << entry.path();
    }
    EXPECT_EQ(files, read_json(kSource / "tests" / "exercises" / "submissions.json")["submissions"].size());
}

// The specificity counts (scripts/rank-probe-cases.py) match the probe files
// case for case: a probe case added or removed without rerunning the script
// leaves file order deciding its hints, and this test says so.
TEST(CaseCounts, EveryProbeFileHasACountForEachOfItsCases) {
    const json counts = read_json(kExercises / "probes" / "case-counts.json");
    ASSERT_GT(counts["mistakes"].get<int>(), 100);
    const json manifest = read_json(kExercises / "exercises.json");
    std::size_t files = 0;
    for (const auto& e : manifest["exercises"]) {
        if (!e.contains("probes")) continue;
        ++files;
        const std::string name = fs::path(e["probes"].get<std::string>()).filename().string();
        ASSERT_TRUE(counts["files"].contains(name)) << name << ": no counts; run scripts/rank-probe-cases.py";
        const json probes = read_json(kExercises / e["probes"].get<std::string>());
        const json& entries = counts["files"][name];
        ASSERT_EQ(entries.size(), probes["functions"].size()) << name << ": run scripts/rank-probe-cases.py";
        for (std::size_t k = 0; k < entries.size(); ++k)
            EXPECT_EQ(entries[k].size(), probes["functions"][k]["cases"].size())
                << name << " functions[" << k << "]: run scripts/rank-probe-cases.py";
    }
    EXPECT_EQ(files, counts["files"].size());
}

// Of a function's failing cases, the hint is the one the fewest recorded
// mistakes fail: a board that ignores its cells' kt fails three cases of
// the second shadow_factor entry, and its hint is the rarest of them.
TEST(CaseCounts, TheHintIsTheMostSpecificFailingCase) {
    TempDir dir;
    const Result r = check(dir, {"3", (kSource / "tests" / "exercises" / "independent" / "03" / "wrong-board-first-material.glsl").string(), "--json"});
    ASSERT_EQ(r.status, 1) << r.out << r.err;
    const json report = json::parse(r.out);
    const json counts = read_json(kExercises / "probes" / "case-counts.json")["files"]["03-shadows.json"];
    int best = -1, best_count = 1 << 30;
    for (std::size_t k = 0; k < report["probes"].size(); ++k)
        for (const auto& f : report["probes"][k]["failures"]) {
            const int n = counts[k][f["case"].get<std::size_t>()].get<int>();
            if (n < best_count) best_count = n, best = static_cast<int>(k) * 1000 + f["case"].get<int>();
        }
    ASSERT_GE(best, 0) << r.out;
    const json& chosen = report["probes"][static_cast<std::size_t>(best / 1000)]["failures"];
    std::string expected;
    for (const auto& f : chosen)
        if (f["case"].get<int>() == best % 1000) expected = f["message"];
    EXPECT_EQ(report["first_hint"], expected);
}

// Every formula that exercises.md says passes has a right file written with
// it (tagged "alternative" in submissions.json or an independent set's
// cases.json, whose tests require it to PASS): a stated alternative that no
// file exercises could fail a student unseen.
TEST(StatedAlternatives, EachFormulaTheGuideAllowsHasARightSubmission) {
    const auto squeeze = [](const std::string& text) {
        std::string out;
        for (char c : text) {
            const bool space = std::isspace(static_cast<unsigned char>(c));
            if (space && (out.empty() || out.back() == ' ')) continue;
            out += space ? ' ' : c;
        }
        return out;
    };
    const std::string guide = squeeze(read_file(kSource / "docs" / "exercises.md"));
    const std::vector<std::string> stated = {
        "the algebraic or the geometric roots",
        "`b² − c` as in the header",
        "the stable form of the tracer",
        "`reflect()` / `refract()` or by hand",
        "`acos(d.y) / π` as in exercise 4's header",
        "the tracer's `atan(|d.xz|, d.y) / π`",
        "`0.5 − asin(d.y) / π`",
        "`error = 1e-6 * length(p)`",
    };
    // The project's submissions (exercise.Submissions) and the two
    // independent sets (exercise.independent, exercise.independent2,
    // exercise.independent3) each
    // require a right file's PASS.
    std::map<std::string, int> right;
    json files = read_json(kSource / "tests" / "exercises" / "submissions.json")["submissions"];
    for (const char* set : {"independent", "independent2", "independent3"}) {
        const json cases = read_json(kSource / "tests" / "exercises" / set / "cases.json");
        for (const auto& c : cases["cases"]) files.push_back(c);
    }
    for (const auto& s : files) {
        if (!s.contains("alternative")) continue;
        const std::string phrase = s["alternative"];
        EXPECT_EQ(s["verdict"], "pass") << s["file"] << " is tagged with a stated alternative but expected to fail";
        EXPECT_NE(std::find(stated.begin(), stated.end(), phrase), stated.end()) << s["file"] << ": \"" << phrase << "\" is not in the list";
        ++right[phrase];
    }
    for (const auto& phrase : stated) {
        EXPECT_TRUE(contains(guide, phrase)) << "docs/exercises.md no longer says \"" << phrase << "\"";
        EXPECT_GT(right[phrase], 0) << "no right submission is written with \"" << phrase << "\"";
    }
}

// Every stage of the library that a file may bring ends its guarded block
// with its marker, by which the checker knows the tracer's own stage in a
// student's program (a stage without one could be handed in unwritten).
TEST(OneInclude, EveryStageOfTheLibraryEndsWithItsMarker) {
    const std::regex open_re(R"((?:#ifndef |!defined\()WHITTED_OWN_([A-Z_]+))");
    std::size_t stages = 0;
    for (const auto& entry : fs::directory_iterator(kShaders / "lib")) {
        if (entry.path().extension() != ".glsl") continue;
        const std::string text = read_file(entry.path());
        for (auto it = std::sregex_iterator(text.begin(), text.end(), open_re); it != std::sregex_iterator(); ++it) {
            const std::string stage = (*it)[1].str();
            std::string lower = stage;
            for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            const std::size_t begin = static_cast<std::size_t>(it->position()), end = text.find("#endif  // WHITTED_OWN_" + stage + "\n", begin);
            ASSERT_NE(end, std::string::npos) << entry.path() << ": the block of WHITTED_OWN_" << stage << " ends with `#endif  // WHITTED_OWN_" << stage << "`";
            const std::string marker = "void whitted_library_" + lower + "() {}";
            const std::size_t at = text.rfind(marker, end);
            EXPECT_TRUE(at != std::string::npos && at > begin && text.find("#endif", at) == end)
                << entry.path() << ": WHITTED_OWN_" << stage << "'s block does not end with " << marker;
            ++stages;
        }
    }
    EXPECT_GE(stages, 14u);
}

// A file that defines a stage's WHITTED_OWN_ macro and the stage replaces
// the tracer's: here a direct light of one flat colour, which the tracer's
// Phong shading never gives, and which stages after it (trace()) use.
TEST(OneInclude, AStageInTheStudentsFileReplacesTheTracersOwn) {
    whitted::Inputs inputs;
    TempDir dir;
    const fs::path mine = dir.write("flat.glsl",
                                    "#define WHITTED_OWN_SHADE\n"
                                    "vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m) { return vec3(0.25, 0.5, 1.0); }\n"
                                    "#include \"whitted.frag.glsl\"\n");
    const fs::path scene = kSource / "scenes" / "exercises" / "phong.json";
    auto render = [&](const std::vector<std::string>& shader, const std::string& out) {
        std::vector<std::string> args{"render", scene.string(), "--width", "40", "--height", "30", "--depth", "0", "-o", (dir / out).string()};
        args.insert(args.end(), shader.begin(), shader.end());
        const Result r = whitted(args);
        EXPECT_EQ(r.status, 0) << r.out << r.err;
        return whitted::read_image(dir / out, inputs);
    };
    const whitted::Image yours = render({"--shader", mine.string()}, "flat.exr");
    const whitted::Image tracer = render({}, "tracer.exr");
    ASSERT_EQ(yours.rgb.size(), tracer.rgb.size());
    std::size_t flat = 0, tracer_flat = 0, differ = 0;
    for (std::size_t i = 0; i + 2 < yours.rgb.size(); i += 3) {
        auto is_flat = [&](const whitted::Image& im) {
            return im.rgb[i] == 0.25f && im.rgb[i + 1] == 0.5f && im.rgb[i + 2] == 1.0f;
        };
        flat += is_flat(yours);
        tracer_flat += is_flat(tracer);
        differ += yours.rgb[i] != tracer.rgb[i] || yours.rgb[i + 1] != tracer.rgb[i + 1] || yours.rgb[i + 2] != tracer.rgb[i + 2];
    }
    EXPECT_GT(flat, yours.rgb.size() / 3 / 10) << "the file's direct_light() was not used";
    EXPECT_EQ(tracer_flat, 0u);
    EXPECT_EQ(differ, flat) << "only the surfaces' pixels change; the sky is the tracer's environment()";
}

// ---- plausible wrong solutions ----

struct Mistake {
    std::string name, file, hint, solution;
    int exercise;
    std::vector<std::pair<std::string, std::string>> edits;
};

void PrintTo(const Mistake& m, std::ostream* os) { *os << "exercise " << m.exercise << ": " << m.name; }

std::vector<Mistake> mistakes() {
    std::vector<Mistake> out;
    std::vector<ExerciseFiles> ex = exercises();
    const json list = read_json(kSource / "tests" / "exercises" / "mistakes.json");
    for (const auto& m : list["mistakes"]) {
        Mistake k{m["name"], m["file"], m["hint"], "", m["exercise"].get<int>(), {}};
        for (const auto& e : ex)
            if (e.number == k.exercise) k.solution = e.id + ".glsl";
        for (const auto& e : m["edits"]) k.edits.emplace_back(e["from"], e["to"]);
        out.push_back(std::move(k));
    }
    return out;
}

class WrongSolution : public ::testing::TestWithParam<Mistake> {};

TEST_P(WrongSolution, FailsWithAHintAtTheMistake) {
    const Mistake& m = GetParam();
    TempDir dir;
    // The tracer with the mistake: a copy of shaders/ with one file edited.
    const fs::path shaders = dir / "shaders";
    fs::copy(kShaders, shaders, fs::copy_options::recursive);
    // Its stages stand for a student's: without the marker by which the
    // checker knows the tracer's own stages (a student's copy of a stage has none).
    for (const auto& entry : fs::recursive_directory_iterator(shaders / "lib")) {
        if (entry.path().extension() != ".glsl") continue;
        std::string lib = read_file(entry.path());
        for (auto at = lib.find("void whitted_library_"); at != std::string::npos; at = lib.find("void whitted_library_", at))
            lib.erase(at, lib.find('\n', at) + 1 - at);
        dir.write(fs::relative(entry.path(), dir.path()).string(), lib);
    }
    const fs::path file = shaders / m.file;
    std::string text = read_file(file);
    for (const auto& [from, to] : m.edits) {
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << m.file << " no longer holds \"" << from << "\": update tests/exercises/mistakes.json";
        ASSERT_EQ(text.find(from, at + 1), std::string::npos) << "\"" << from << "\" occurs twice in " << m.file;
        text.replace(at, from.size(), to);
    }
    dir.write("shaders/" + m.file, text);

    // The solution includes the edited tracer beside it ("../../whitted.frag.glsl"),
    // outside its own folder: the include root is the copy's.
    const Result r = check(dir, {std::to_string(m.exercise), (shaders / "exercises" / "solutions" / m.solution).string(),
                                 "--include-root", shaders.string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "FAIL  ")) << r.out;
    // The first hint names the mistake's function or quantity.
    std::smatch first;
    ASSERT_TRUE(std::regex_search(r.out, first, std::regex("hint: (.*)"))) << r.out;
    EXPECT_TRUE(contains(first[1].str(), m.hint)) << "the first hint does not mention \"" << m.hint << "\":\n" << r.out;
}

INSTANTIATE_TEST_SUITE_P(Mistakes, WrongSolution, ::testing::ValuesIn(mistakes()), [](const auto& p) {
    std::string n = "ex" + std::to_string(p.param.exercise) + "_" + p.param.name;
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
});

// ---- submissions the checker was not designed for ----

struct Submission {
    std::string file, verdict, function;
    int exercise;
};

void PrintTo(const Submission& s, std::ostream* os) { *os << s.file; }

std::vector<Submission> submissions() {
    std::vector<Submission> out;
    const json list = read_json(kSource / "tests" / "exercises" / "submissions.json");
    for (const auto& s : list["submissions"])
        out.push_back({s["file"], s["verdict"], s.value("function", std::string()), s["exercise"].get<int>()});
    return out;
}

class StudentSubmission : public ::testing::TestWithParam<Submission> {};

// A right one passes; a wrong one fails with a first hint that names the
// function that holds its mistake.
TEST_P(StudentSubmission, GetsItsVerdictAndAHintAtTheMistake) {
    const Submission& s = GetParam();
    TempDir dir;
    const Result r = check(dir, {std::to_string(s.exercise), (kSource / "tests" / "exercises" / "submissions" / s.file).string()});
    if (s.verdict == "pass") {
        EXPECT_EQ(r.status, 0) << r.out << r.err;
        return;
    }
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    std::smatch first;
    ASSERT_TRUE(std::regex_search(r.out, first, std::regex("hint: (.*)"))) << r.out;
    EXPECT_TRUE(contains(first[1].str(), s.function)) << "the first hint does not name " << s.function << ":\n" << r.out;
}

INSTANTIATE_TEST_SUITE_P(Submissions, StudentSubmission, ::testing::ValuesIn(submissions()), [](const auto& p) {
    std::string n = p.param.file.substr(0, p.param.file.size() - 5);  // without .glsl
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return "ex" + n;
});

// ---- shaders that cannot be compared ----

// Exercise 8's student file with its main() replaced, and its
// sample_position() written (the probe of a stub's would fail first).
std::string exercise8_with_main(const std::string& main_body) {
    std::string text = read_file(kExercises / "08-antialiasing.glsl");
    const std::string todo = "return vec2(pixel) + vec2(0.5);  // TODO: the sample, not the pixel's centre";
    EXPECT_NE(text.find(todo), std::string::npos);
    text.replace(text.find(todo), todo.size(), "return vec2(pixel) + (vec2(a, b) + offset) / float(aa);");
    const auto at = text.find("void main() {");
    EXPECT_NE(at, std::string::npos);
    const auto end = text.find("\n}\n", at);
    return text.substr(0, at) + "void main() {\n" + main_body + "\n}\n" + text.substr(end + 3);
}

TEST(CheckProblems, ACompileErrorIsShownWithTheStudentsFileAndLine) {
    TempDir dir;
    std::string text = read_file(kExercises / "02-phong.glsl");
    const std::string from = "return 0.0;  // TODO";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "return r_dot_v ^ shininess;");
    const fs::path student = dir.write("mine.glsl", text);
    const Result r = check(dir, {"2", student.string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "FAIL  ")) << r.out;
    EXPECT_TRUE(contains(r.out, "does not compile")) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("mine\\.glsl:[0-9]+:[0-9]+: error"))) << r.out;
    // The program is named by the student's file, not by the tracer's
    // prelude the host put in front of it.
    EXPECT_TRUE(contains(r.out, "mine.glsl: the shader does not compile")) << r.out;
    EXPECT_FALSE(contains(r.out, "prelude.glsl: the shader")) << r.out;
    // An error in the student's own code is not blamed on the probe that
    // happened to compile it first.
    EXPECT_FALSE(contains(r.out, "your shader, probe")) << r.out;
    EXPECT_FALSE(contains(r.out, "keep its name and arguments")) << r.out;
}

TEST(CheckProblems, AProbeThatCannotCallTheStudentsFunctionSaysSo) {
    TempDir dir;
    std::string text = read_file(kExercises / "03-shadows.glsl");
    const std::string from = "vec3 shadow_factor(Ray ray, float dist) {";
    ASSERT_NE(text.find(from), std::string::npos);
    // Another argument list: the stage no longer fits the tracer's call.
    text.replace(text.find(from), from.size(), "vec3 shadow_factor(Ray ray, float dist, int extra) {");
    const Result r = check(dir, {"3", dir.write("mine.glsl", text).string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "unresolved reference to function `shadow_factor'")) << r.out;
    EXPECT_TRUE(contains(r.out, "keep its name and arguments")) << r.out;
}

TEST(CheckProblems, AMissingOwnDefineIsNamedAsSuch) {
    TempDir dir;
    std::string text = read_file(kExercises / "03-shadows.glsl");
    const std::string line = "#define WHITTED_OWN_SHADOW";
    ASSERT_NE(text.find(line), std::string::npos);
    text.replace(text.find(line), line.size(), "// (deleted)");
    const Result r = check(dir, {"3", dir.write("mine.glsl", text).string(), "--json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["failing"], "problem");
    const std::string hint = j["first_hint"];
    EXPECT_TRUE(contains(hint, "mine.glsl: the line `#define WHITTED_OWN_SHADOW` of the exercise's file is missing")) << hint;
    EXPECT_FALSE(contains(hint, "your shader, probe")) << hint;
    EXPECT_TRUE(contains(hint, "put it back above the #include line")) << hint;
}

// Undefined behaviour that llvmpipe forgives, certain to be reached, fails
// though every probe and view agrees: a stack indexed one past its end (the
// checker's programs check the student's indices) and a sum read before it
// has a value.
TEST(CheckProblems, UndefinedBehaviourThatThisDriverForgivesFails) {
    TempDir dir;
    const fs::path sets = kSource / "tests" / "exercises" / "independent2";
    Result r = check(dir, {"5", (sets / "05" / "wrong-one-based-stack.glsl").string(), "--json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    json j = json::parse(r.out);
    EXPECT_EQ(j["failing"], "undefined") << r.out;
    ASSERT_EQ(j["undefined"].size(), 1u) << r.out;
    std::string u = j["undefined"][0];
    EXPECT_TRUE(contains(u, "wrong-one-based-stack.glsl: an index outside one of your arrays, in probe trace")) << u;
    EXPECT_TRUE(contains(u, "your arrays: `origins` (line 40)")) << u;
    r = check(dir, {"8", (sets / "08" / "wrong-uninitialised-sum.glsl").string(), "--json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    j = json::parse(r.out);
    EXPECT_EQ(j["failing"], "undefined") << r.out;
    ASSERT_EQ(j["undefined"].size(), 1u) << r.out;
    u = j["undefined"][0];
    EXPECT_TRUE(contains(u, "wrong-uninitialised-sum.glsl:41: `sum` (in main()) is read before it is given a value (declared at line 38")) << u;
    for (const auto& p : j["probes"]) EXPECT_TRUE(p["pass"].get<bool>()) << r.out;
    for (const auto& v : j["views"]) EXPECT_TRUE(v["pass"].get<bool>()) << r.out;
    // The text report says it as a FAIL line and a hint.
    r = check(dir, {"8", (sets / "08" / "wrong-uninitialised-sum.glsl").string()});
    EXPECT_TRUE(contains(r.out, "FAIL  undefined        ")) << r.out;
    EXPECT_TRUE(contains(r.out, "hint: every probe and view agrees on this driver, but your code does what GLSL leaves undefined")) << r.out;
}

// Each render process of a check has a memory limit (RLIMIT_DATA, 4 GiB,
// isolated_render.hpp): with a tiny one even the reference solution cannot
// run, which the check reports as whitted's environment (status 3) naming
// the limit. (AddressSanitizer's shadow memory counts as data: those builds
// have no limit, and the check passes.)
TEST(CheckProblems, ARenderProcessHasAMemoryLimit) {
#if defined(__SANITIZE_ADDRESS__)
    constexpr bool sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    constexpr bool sanitized = true;
#else
    constexpr bool sanitized = false;
#endif
#else
    constexpr bool sanitized = false;
#endif
    TempDir dir;
    ASSERT_EQ(setenv("WHITTED_CHECK_MEMORY_MB", "30", 1), 0);
    const Result r = check(dir, {"6", (kExercises / "solutions" / "06-refraction.glsl").string()});
    unsetenv("WHITTED_CHECK_MEMORY_MB");
    if (sanitized) {
        EXPECT_EQ(r.status, 0) << r.out << r.err;
    } else {
        EXPECT_EQ(r.status, 3) << r.out << r.err;
        // A crash, std::bad_alloc, or the driver's own words for a refused
        // allocation (EGL_BAD_ALLOC): each names the limit.
        EXPECT_TRUE(contains(r.err, " 30 MiB of memory")) << r.err;
    }
    // The default limit leaves a check room: the same file passes.
    EXPECT_EQ(check(dir, {"6", (kExercises / "solutions" / "06-refraction.glsl").string()}).status, 0);
}

// A right shadow_factor() (the tracer's own) with a loop of 70,000 turns
// left in it: llvmpipe stops a pixel's loops after 65535 turns in all, so
// its values are not the code's. The check says so, never "wrong shadows".
TEST(CheckProblems, ALoopTheDriverCutShortIsNamedNotJudged) {
    TempDir dir;
    const std::string lib = read_file(kSource / "shaders" / "lib" / "shadow.glsl");
    const std::string open = "#ifndef WHITTED_OWN_SHADOW", close = "#endif  // WHITTED_OWN_SHADOW";
    ASSERT_NE(lib.find(open), std::string::npos);
    ASSERT_NE(lib.find(close), std::string::npos);
    std::string own = lib.substr(lib.find('\n', lib.find(open)) + 1, lib.find(close) - lib.find('\n', lib.find(open)) - 1);
    // Without the line that marks the tracer's own stage (a student's copy of it is theirs).
    const std::string marker = "void whitted_library_shadow()";
    ASSERT_NE(own.find(marker), std::string::npos);
    own.erase(own.find(marker), own.find('\n', own.find(marker)) + 1 - own.find(marker));
    const std::string start = "vec3 shadow_factor(Ray ray, float dist) {\n    vec3 s = vec3(1.0);\n";
    ASSERT_NE(own.find(start), std::string::npos);
    own.insert(own.find(start) + start.size(),
               "    float waste = 0.0;\n    for (int i = 0; i < 70000; ++i) waste += 1e-9;\n    if (waste < 0.0) s = vec3(0.0);\n");
    std::string text = read_file(kExercises / "03-shadows.glsl");
    const std::string stub_begin = "vec3 shadow_factor(Ray ray, float dist) {", stub_end = "    return s;\n}\n";
    const auto a = text.find(stub_begin), b = text.find(stub_end, a);
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    text.replace(a, b + stub_end.size() - a, own);
    const fs::path student = dir.write("mine.glsl", text);
    Result r = check(dir, {"3", student.string(), "--json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["failing"], "problem") << r.out;
    const std::string hint = j["first_hint"];
    EXPECT_TRUE(std::regex_search(hint, std::regex("the GL driver cut short the loops of your shadow_factor in [0-9]+ of its [0-9]+ probe cases"))) << hint;
    EXPECT_TRUE(contains(hint, "a loop of yours that runs far too long")) << hint;
    // The same code without the loop passes: the check judged the loop, not the shadows.
    std::string fine = text;
    fine.replace(fine.find("for (int i = 0; i < 70000; ++i)"), 31, "for (int i = 0; i < 7; ++i)    ");
    r = check(dir, {"3", dir.write("fine.glsl", fine).string()});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
}

TEST(CheckProblems, AnEndlessLoopIsStoppedAndNamed) {
    TempDir dir;
    // The colour is never negative: without the driver's own limit this never ends.
    const fs::path student = dir.write("mine.glsl", exercise8_with_main(
        "    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);\n"
        "    vec3 sum = vec3(0.0);\n"
        "    while (sum.x >= 0.0) sum += trace(primary_ray(vec2(ij) + 0.5), 1.0);\n"
        "    frag_color = vec4(sum, 1.0);"));
    const Result r = check(dir, {"8", student.string(), "--timeout", "1"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "stopped after 1 s on your shader, view \"aa-2\"")) << r.out;
    EXPECT_TRUE(contains(r.out, "a loop that never ends")) << r.out;
    EXPECT_LT(r.seconds, 30.0) << "the check must not wait for the shader";  // a hang guard, not a speed target
}

TEST(CheckProblems, NaNPixelsAreCountedAndExplained) {
    TempDir dir;
    const fs::path student = dir.write("mine.glsl", exercise8_with_main(
        "    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);\n"
        "    vec3 c = trace(primary_ray(vec2(ij) + 0.5), 1.0);\n"
        "    frag_color = vec4(ij.x < 50 ? sqrt(-1.0 - c) : c, 1.0);"));
    const Result r = check(dir, {"8", student.string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    // Columns 0..49 of 200 x 150: the NaN count comes first, and the mean
    // (which cannot include a NaN) is said to be over the others.
    EXPECT_TRUE(std::regex_search(r.out, std::regex("7500 pixels \\(25%\\) are NaN; the others: mean error [0-9.]+ levels, [0-9]+ off"))) << r.out;
    EXPECT_TRUE(contains(r.out, "writes NaN")) << r.out;
    EXPECT_TRUE(contains(r.out, "NaN at x 0..49, y 0..149")) << r.out;
}

// ---- the command line ----

TEST(CheckCommand, ListsTheEightExercises) {
    const Result r = whitted({"check", "--list"});
    EXPECT_EQ(r.status, 0) << r.err;
    for (const auto& e : exercises()) EXPECT_TRUE(contains(r.out, std::to_string(e.number) + "  ")) << r.out;
    EXPECT_EQ(exercises().size(), 8u);
}

TEST(CheckCommand, AnUnknownExerciseIsAUsageErrorListingThem) {
    TempDir dir;
    const Result r = check(dir, {"9", (kExercises / "02-phong.glsl").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "no exercise \"9\"")) << r.err;
    EXPECT_TRUE(contains(r.err, "shadows")) << r.err;
}

TEST(CheckCommand, ListWithAShaderFileIsRefusedNotIgnored) {
    const Result r = whitted({"check", "--list", "3", (kExercises / "03-shadows.glsl").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "check --list [EXERCISE]: lists the exercises, or one exercise's views and probe cases, and takes no shader file"))
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

// Issue 22: each view and probe case with the sentences it cites
// (tests/exercise_citations_test.cpp holds them to the student's text).
TEST(CheckCommand, ListOfAnExercisePrintsEachCaseWithTheSentencesItCites) {
    const Result r = whitted({"check", "--list", "shadows"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "3  shadows: Shadow rays")) << r.out;
    EXPECT_TRUE(contains(r.out, "  view glass-shadow: a glass sphere's shadow lets kt of the light through\n"
                                "      told (product): S_l = product over the surfaces crossed of kt\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "    shadow_factor #0: nothing lies between the point and the light\n"
                                "      told (product): S_l = product over the surfaces crossed of kt\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "told (segment): only surfaces with 0 < t < dist count")) << r.out;
    EXPECT_FALSE(contains(r.out, "told: nothing")) << r.out;
    EXPECT_FALSE(contains(r.out, "1  ray-casting")) << r.out;  // that exercise only

    const Result j = whitted({"check", "--list", "3", "--json"});
    ASSERT_EQ(j.status, 0) << j.err;
    const json list = json::parse(j.out);
    EXPECT_EQ(list["exercise"], 3);
    EXPECT_EQ(list["views"][1]["told"][0]["rule"], "product");
    EXPECT_EQ(list["views"][1]["told"][0]["ca"], "S_l = producte dels kt de les superfícies travessades");
    EXPECT_EQ(list["probes"][0]["function"], "shadow_factor");
    EXPECT_EQ(list["probes"][0]["cases"][0]["told"][0]["en"], "S_l = product over the surfaces crossed of kt");

    const Result bad = whitted({"check", "--list", "9"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_TRUE(contains(bad.err, "no exercise \"9\"")) << bad.err;
}

TEST(CheckCommand, AMissingShaderNamesTheFileAndTheStart) {
    TempDir dir;
    const Result r = check(dir, {"shadows", (dir / "nope.glsl").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.err, "nope.glsl: no such shader file (start from")) << r.err;
    EXPECT_TRUE(contains(r.err, "03-shadows.glsl")) << r.err;
}

// Exercise 3's rules (the "told" its probe cases cite), from the real manifest.
std::string exercise3_told() {
    const json manifest = read_json(kExercises / "exercises.json");
    for (const auto& e : manifest["exercises"])
        if (e["number"] == 3) return e["told"].dump();
    return "{}";
}

// Exercise 3 with its own probe file: the real one, with `edit` applied.
fs::path exercise3_with_probes(const TempDir& dir, const std::string& from, const std::string& to) {
    std::string probes = read_file(kExercises / "probes" / "03-shadows.json");
    const auto at = probes.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) probes.replace(at, from.size(), to);
    // Its paths, made absolute: the copy lives elsewhere.
    const std::regex path_re(R"re("(shadow_factor\.glsl|\.\./\.\./\.\./scenes/[^"]+)")re");
    std::string absolute;
    std::size_t last = 0;
    for (auto it = std::sregex_iterator(probes.begin(), probes.end(), path_re); it != std::sregex_iterator(); ++it) {
        absolute += probes.substr(last, static_cast<std::size_t>(it->position(0)) - last);
        absolute += "\"" + (kExercises / "probes" / (*it)[1].str()).lexically_normal().string() + "\"";
        last = static_cast<std::size_t>(it->position(0) + it->length(0));
    }
    probes = absolute + probes.substr(last);
    dir.write("probes.json", probes);
    const std::string manifest = R"({ "exercises": [ { "number": 3, "name": "shadows", "title": "Shadow rays", "student": ")" +
                                 (kExercises / "03-shadows.glsl").string() + R"(", "solution": ")" +
                                 (kExercises / "solutions" / "03-shadows.glsl").string() +
                                 R"(", "probes": "probes.json", "told": )" + exercise3_told() + R"(, "views": [ { "name": "v", "scene": ")" +
                                 (kSource / "scenes" / "exercises" / "shadows.json").string() + R"(", "width": 16, "height": 12 } ] } ] })";
    return dir.write("exercises.json", manifest);
}

TEST(CheckCommand, ABrokenProbeFileNamesTheKey) {
    TempDir dir;
    const fs::path manifest = exercise3_with_probes(dir, R"("type": "vec3", "abs": 1e-4)", R"("type": "vec5", "abs": 1e-4)");
    const Result r = whitted({"check", "--exercises", manifest.string(), "3", (kExercises / "solutions" / "03-shadows.glsl").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(probes\.json:[0-9]+:[0-9]+: functions\[0\]\.results\[0\]\.type: must be float, int, bool, vec2 or vec3)")))
        << r.err;
}

// A probe file whose stated value the solution does not give is whitted's
// bug: status 3, and the student is not blamed.
TEST(CheckCommand, ASolutionThatDisagreesWithItsProbeFileIsAnEnvironmentError) {
    TempDir dir;
    const fs::path manifest = exercise3_with_probes(dir, R"x("told": ["product"], "expect": [[1, 1, 1]])x", R"x("told": ["product"], "expect": [[0.5, 1, 1]])x");
    const Result r = whitted({"check", "--exercises", manifest.string(), "3", (kExercises / "solutions" / "03-shadows.glsl").string()});
    EXPECT_EQ(r.status, 3) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "the reference solution disagrees with")) << r.err;
    EXPECT_TRUE(contains(r.err, "S: expected (0.5, 1, 1), got (1, 1, 1)")) << r.err;
    EXPECT_TRUE(contains(r.err, "not in your shader")) << r.err;
}

TEST(CheckCommand, ABrokenManifestNamesTheKey) {
    TempDir dir;
    const fs::path manifest = dir.write("exercises.json", R"({ "exercises": [ { "name": "x", "title": "X", "student": "a.glsl",
        "solution": "b.glsl", "switches": { "shadow": true }, "views": [ { "name": "v", "scene": "s.json" } ] } ] })");
    const Result r = whitted({"check", "--exercises", manifest.string(), "--list"});
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.err, "exercises[0].switches.shadow: unknown switch")) << r.err;
}

// ---- the contact sheet ----

TEST(Sheet, HoldsTheFramesRenderMakesInAGridWithLabels) {
    whitted::Inputs inputs;
    TempDir dir;
    const std::string seed = (kSource / "scenes" / "seed.json").string();
    const Result r = whitted({"sheet", seed, "--width", "64", "--height", "48", "-o", (dir / "sheet.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const whitted::Image sheet = whitted::read_image(dir / "sheet.png", inputs);
    // 7 depths and the antialiased 8: two rows of four, 8-pixel gaps, a
    // 34-pixel title and a 26-pixel label under each frame.
    EXPECT_EQ(sheet.width, 8 + 4 * (64 + 8));
    EXPECT_EQ(sheet.height, 34 + 2 * (48 + 26 + 8));

    // Frame 5 (depth 4, the first of the second row) is render's picture.
    ASSERT_EQ(whitted({"render", seed, "--width", "64", "--height", "48", "--depth", "4", "-o", (dir / "d4.png").string()}).status, 0);
    const whitted::Image frame = whitted::read_image(dir / "d4.png", inputs);
    const int x0 = 8, y0 = 34 + (48 + 26 + 8);
    int differ = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c)
                differ += whitted::to_8bit(sheet.pixel(x0 + x, y0 + y)[c]) != whitted::to_8bit(frame.pixel(x, y)[c]);
    EXPECT_EQ(differ, 0);
    // The label strip under it holds text: bright pixels on the dark ground.
    int bright = 0;
    for (int y = y0 + 48; y < y0 + 48 + 26; ++y)
        for (int x = x0; x < x0 + 64; ++x) bright += sheet.pixel(x, y)[0] > 0.5f;
    EXPECT_GT(bright, 20);
}

TEST(Sheet, ABadDepthListIsAUsageError) {
    TempDir dir;
    const Result r = whitted({"sheet", (kSource / "scenes" / "seed.json").string(), "--depths", "0,99", "-o", (dir / "s.png").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_FALSE(fs::exists(dir / "s.png"));
}

}  // namespace
