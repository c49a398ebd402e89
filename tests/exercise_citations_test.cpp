// Issue 22, item 1: the checker holds a student only to what the student
// was told. Every view and probe case cites, by id, the rules it tests
// (exercises.json "told"), and each rule is a sentence of the student's
// text: verbatim in the stub's header (the comment before "your code") or
// in docs/exercises.md's section for the exercise, and its counterpart in
// docs/exercises.ca.md's. Compared after removing backticks and collapsing
// whitespace; nothing fuzzier. No GL.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "classroom/citations.hpp"
#include "classroom/exercise_manifest.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "temp_dir.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using whitted::test::read_file;
using whitted::test::TempDir;
namespace cls = whitted::classroom;

const fs::path kSource = WHITTED_SOURCE_DIR;
const fs::path kExercises = kSource / "shaders" / "exercises";
const fs::path kGuide = kSource / "docs" / "exercises.md";
const fs::path kCatalan = kSource / "docs" / "exercises.ca.md";

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(Citations, NormalisingRemovesBackticksAndCollapsesWhitespaceOnly) {
    EXPECT_EQ(cls::normalise_citation("  `hit.t`,\n//   the hit\t so far "), "hit.t, // the hit so far");
    EXPECT_EQ(cls::normalise_citation("0 < t < dist"), "0 < t < dist");
    EXPECT_NE(cls::normalise_citation("0 <= t"), cls::normalise_citation("0 < t"));
}

TEST(Citations, TheHeaderIsTheCommentBeforeYourCode) {
    whitted::Inputs inputs;
    const std::string h = cls::stub_header(kExercises / "03-shadows.glsl", inputs);
    EXPECT_TRUE(contains(h, "Exercise 3: shadow rays.")) << h;
    EXPECT_TRUE(contains(h, " S_l = product over the surfaces crossed of kt")) << h;
    EXPECT_FALSE(contains(h, "#define")) << h;
    EXPECT_FALSE(contains(h, "S_l for the shadow ray `ray`")) << h;  // the function's comment, after the marker
    const std::string s = cls::guide_section(kGuide, 3, inputs);
    EXPECT_EQ(s.rfind("## 3. Shadow rays", 0), 0u) << s;
    EXPECT_FALSE(contains(s, "## 4.")) << s;
}

// The real manifest and probe files: every view and case cites at least
// one rule, and every rule's texts are where they say.
TEST(Citations, EveryViewAndProbeCaseCitesWhatTheStudentWasTold) {
    whitted::Inputs inputs;
    const auto exercises = cls::load_exercises(kExercises / "exercises.json", inputs);  // an unknown id would throw here
    ASSERT_EQ(exercises.size(), 8u);
    EXPECT_EQ(joined(cls::citation_problems(exercises, kGuide, kCatalan, inputs)), "");
    std::size_t cases = 0, views = 0;
    for (const auto& e : exercises) {
        EXPECT_FALSE(e.told.empty()) << e.id();
        EXPECT_FALSE(e.probes.empty()) << e.id();
        views += e.views.size();
        for (const auto& f : e.probes) cases += f.cases.size();
    }
    EXPECT_GE(views, 19u);
    EXPECT_GE(cases, 200u);
}

// A copy of shaders/exercises (the manifest, the probe files and the stubs:
// what load_exercises and the citations read) with one text replaced.
struct Copy {
    TempDir dir;
    fs::path manifest;
    Copy() {
        fs::create_directories(dir / "exercises" / "probes");
        for (const auto& entry : fs::directory_iterator(kExercises))
            if (entry.is_regular_file()) fs::copy_file(entry.path(), dir / "exercises" / entry.path().filename());
        for (const auto& entry : fs::directory_iterator(kExercises / "probes"))
            if (entry.path().extension() == ".json") fs::copy_file(entry.path(), dir / "exercises" / "probes" / entry.path().filename());
        manifest = dir / "exercises" / "exercises.json";
    }
    void edit(const std::string& file, const std::string& from, const std::string& to) {
        const fs::path p = dir / "exercises" / file;
        std::string text = read_file(p);
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << file << ": " << from;
        text.replace(at, from.size(), to);
        dir.write(("exercises/" + file), text);
    }
    std::string problems() const {
        whitted::Inputs inputs;
        return joined(cls::citation_problems(cls::load_exercises(manifest, inputs), kGuide, kCatalan, inputs));
    }
};

TEST(Citations, TheUntouchedCopyPasses) {
    Copy c;
    EXPECT_EQ(c.problems(), "");
}

TEST(Citations, AnEnglishTextThatIsNotInTheStudentsTextIsRejected) {
    Copy c;
    c.edit("exercises.json", R"("en": "only surfaces with 0 < t < dist count")", R"("en": "only surfaces with 0 <= t <= dist count")");
    const std::string p = c.problems();
    EXPECT_TRUE(contains(p, "exercise 3, rule segment: its \"en\" text \"only surfaces with 0 <= t <= dist count\" is in neither")) << p;
    EXPECT_FALSE(contains(p, "\"ca\"")) << p;
}

TEST(Citations, ASentenceAfterTheYourCodeMarkerIsNotTheHeader) {
    Copy c;
    // Exercise 1's hit_sphere_surface() comment, below the marker: the
    // student may delete it, so it is no contract.
    c.edit("exercises.json", R"("en": "disc < 0: no hit")", R"("en": "The closest hit of the ray with the sphere (center, radius) with 0 < t < t_max.")");
    EXPECT_TRUE(contains(c.problems(), "exercise 1, rule miss: its \"en\" text")) << c.problems();
}

TEST(Citations, ACatalanTextThatIsNotInTheCatalanGuideIsRejected) {
    Copy c;
    c.edit("exercises.json", R"("ca": "només compten les superfícies amb 0 < t < dist")", R"("ca": "only surfaces with 0 < t < dist count")");
    const std::string p = c.problems();
    EXPECT_TRUE(contains(p, "exercise 3, rule segment: its \"ca\" text \"only surfaces with 0 < t < dist count\" is not in section 3 of")) << p;
}

TEST(Citations, AnotherExercisesSectionDoesNotCount) {
    Copy c;
    // Exercise 2's sentence, cited by exercise 3.
    c.edit("exercises.json", R"("en": "only surfaces with 0 < t < dist count")", R"("en": "a light with N·L <= 0 adds nothing, neither diffuse nor specular")");
    EXPECT_TRUE(contains(c.problems(), "exercise 3, rule segment")) << c.problems();
}

TEST(Citations, ACaseOrViewThatCitesNothingIsReported) {
    Copy c;
    c.edit("probes/03-shadows.json", R"("told": ["product"])", R"("told": [])");
    c.edit("exercises.json", R"(, "told": ["product"] })", " }");
    const std::string p = c.problems();
    EXPECT_TRUE(contains(p, "exercise 3, shadow_factor #0: nothing lies between the point and the light (")) << p;
    EXPECT_TRUE(contains(p, "probes/shadows.json): cites no rule")) << p;
    EXPECT_TRUE(contains(p, "exercise 3, view glass-shadow: cites no rule")) << p;
}

TEST(Citations, AnUnknownIdIsALoadErrorNamingTheCaseAndTheNearestId) {
    whitted::Inputs inputs;
    Copy c;
    c.edit("probes/03-shadows.json", R"("told": ["product"])", R"("told": ["prodcut"])");
    try {
        cls::load_exercises(c.manifest, inputs);
        FAIL() << "loaded";
    } catch (const whitted::InputError& e) {
        const std::string m = e.what();
        EXPECT_TRUE(contains(m, "03-shadows.json: functions[0] (shadow_factor) cases[0] (\"nothing lies between the point and the light\")")) << m;
        EXPECT_TRUE(contains(m, "told: unknown rule \"prodcut\" (did you mean \"product\"?)")) << m;
        EXPECT_TRUE(contains(m, "Cite one of them, or add the sentence")) << m;
    }
}

TEST(Citations, AnUnknownIdInAViewIsALoadError) {
    whitted::Inputs inputs;
    Copy c;
    c.edit("exercises.json", R"("told": ["product"] })", R"("told": ["shadow"] })");
    try {
        cls::load_exercises(c.manifest, inputs);
        FAIL() << "loaded";
    } catch (const whitted::InputError& e) {
        const std::string m = e.what();
        EXPECT_TRUE(contains(m, "(view glass-shadow): told: unknown rule \"shadow\"")) << m;
        EXPECT_TRUE(contains(m, "exercise 3's rules")) << m;
    }
}

TEST(Citations, ARuleWithoutItsCatalanTextIsALoadError) {
    whitted::Inputs inputs;
    Copy c;
    c.edit("exercises.json", R"("ca": "només compten les superfícies amb 0 < t < dist")", R"("cat": "només compten les superfícies amb 0 < t < dist")");
    try {
        cls::load_exercises(c.manifest, inputs);
        FAIL() << "loaded";
    } catch (const whitted::InputError& e) {
        EXPECT_TRUE(contains(e.what(), "exercises[2].told.segment.ca: missing")) << e.what();
    }
}

}  // namespace
