// Issue 23: a submission touches nothing but its own row. The parts that
// need no GL, each by the hundred: the output folder against links planted
// at every path, names from a byte generator, includes of every kind, and
// the walk of a class folder (the whole class end to end is
// tests/hostile/, group "class").
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "classroom/exercise_check.hpp"
#include "classroom/gradebook.hpp"
#include "classroom/submissions.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/output_tree.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"
#include "gl/undefined_checks.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using whitted::test::TempDir;

namespace {

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The inverse of escaped_name, for the round trip.
std::string unescape(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '\\') {
            out += s[i];
            continue;
        }
        const char c = s.at(++i);
        if (c == '\\') out += '\\';
        else if (c == 'n') out += '\n';
        else if (c == 't') out += '\t';
        else if (c == 'r') out += '\r';
        else if (c == 'x') {
            out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else
            ADD_FAILURE() << "unknown escape \\" << c << " in " << s;
    }
    return out;
}

bool valid_utf8(const std::string& s) {
    try {
        (void)nlohmann::json(s).dump();  // nlohmann refuses invalid UTF-8
        return true;
    } catch (const nlohmann::json::exception&) {
        return false;
    }
}

// Names a student might choose, from a seeded byte generator, with the
// troublemakers every run should meet.
std::vector<std::string> hostile_names(std::size_t count) {
    std::vector<std::string> names = {"=1+1", "+1+1", "-2", "@SUM(A1)", "\tx", "\rx", "a,b", "a\"b", "a'b", "back\\slash",
                                      "line\nbreak", "zed\nzed 01-ray-casting PASS", "caf\xe9", "\xff\xfe", "\xc0\x80", "\xed\xa0\x80",
                                      "\xe2\x80\xae" "evil", "\xe2\x81\xa6x", "\xc2\x85", "\x1b[31mred", "--help", "-rf", "%41", "students",
                                      "gradebook.csv", "gradebook.json", "skipped.csv", "a b", "\xe5\xad\xa6\xe7\x94\x9f"};
    std::mt19937 rng(23);
    std::uniform_int_distribution<int> len(1, 24), byte(1, 255);
    while (names.size() < count) {
        std::string n;
        for (int k = len(rng); k > 0; --k) {
            char c = static_cast<char>(byte(rng));
            if (c == '/') c = '_';
            n += c;
        }
        if (n == "." || n == ".." || n[0] == '.') n = "x" + n;
        names.push_back(n);
    }
    return names;
}

}  // namespace

// ---- names ----

TEST(Names, EveryByteStringEscapesToValidUtf8AndBack) {
    for (const std::string& name : hostile_names(2000)) {
        const std::string e = whitted::escaped_name(name);
        EXPECT_TRUE(valid_utf8(e)) << whitted::printable(e);
        EXPECT_EQ(unescape(e), name) << whitted::printable(e);
        // Nothing a terminal would obey, and no line break of any kind.
        for (unsigned char c : e) EXPECT_TRUE(c >= 0x20 && c != 0x7f) << whitted::printable(e);
        EXPECT_FALSE(contains(e, "\xe2\x80\xae") || contains(e, "\xe2\x80\xa8") || contains(e, "\xc2\x85")) << whitted::printable(e);
    }
    EXPECT_EQ(whitted::escaped_name("ann"), "ann");
    EXPECT_EQ(whitted::escaped_name("caf\xc3\xa9"), "caf\xc3\xa9");  // valid UTF-8 stays
    EXPECT_EQ(whitted::escaped_name("caf\xe9"), "caf\\xe9");
    EXPECT_EQ(whitted::escaped_name("a\nb\\"), "a\\nb\\\\");
}

TEST(Names, CsvCellsAreQuotedAndNeverFormulas) {
    for (const std::string& name : hostile_names(2000)) {
        const std::string cell = whitted::csv_cell(whitted::escaped_name(name));
        // A spreadsheet starts a formula at the first character of the
        // cell's value: after an opening quote, or at the start.
        const std::string value = !cell.empty() && cell[0] == '"' ? cell.substr(1) : cell;
        ASSERT_FALSE(value.empty()) << cell;
        EXPECT_TRUE(std::string("=+-@\t\r").find(value[0]) == std::string::npos) << cell;
        // RFC 4180: a cell with a comma or a quote is quoted, and its quotes doubled.
        if (cell.find_first_of(",\"") != std::string::npos) {
            ASSERT_EQ(cell.front(), '"') << cell;
            ASSERT_EQ(cell.back(), '"') << cell;
            const std::string inner = cell.substr(1, cell.size() - 2);
            for (std::size_t i = 0; i < inner.size(); ++i)
                if (inner[i] == '"') {
                    EXPECT_EQ(inner.at(++i), '"') << cell;
                }
        }
    }
    EXPECT_EQ(whitted::csv_cell("=1+1"), "\"'=1+1\"");
    EXPECT_EQ(whitted::csv_cell("@SUM(A1)"), "\"'@SUM(A1)\"");
    EXPECT_EQ(whitted::csv_cell("ann"), "ann");
}

TEST(Names, StudentFoldersAreOneComponentAndDistinct) {
    std::map<std::string, std::string> seen;
    const auto names = hostile_names(3000);
    for (const std::string& name : names) {
        const std::string f = whitted::classroom::student_folder(name);
        EXPECT_TRUE(whitted::is_path_component(f)) << whitted::printable(f);
        EXPECT_NE(f[0], '.') << f;
        EXPECT_LE(f.size(), 200u);
        for (unsigned char c : f) EXPECT_TRUE(std::isalnum(c) || c == '%' || c == '.' || c == '_' || c == '-' || c == '~') << f;
        const auto [it, fresh] = seen.emplace(f, name);
        EXPECT_TRUE(fresh || it->second == name) << f << " for two names";
    }
    // Long names are cut with a hash, still distinct.
    const std::string a(250, 'a'), b = std::string(249, 'a') + "b";
    EXPECT_NE(whitted::classroom::student_folder(a), whitted::classroom::student_folder(b));
    EXPECT_EQ(whitted::classroom::student_folder("caf\xe9"), "caf%E9");
    EXPECT_EQ(whitted::classroom::student_folder(".git"), "%2Egit");
}

// ---- the output folder ----

namespace {

// What a student could plant at a path of the output folder.
enum class Plant { LinkToFile, LinkToFolder, Dangling, Loop, HardLink, Fifo, None };
const Plant kPlants[] = {Plant::LinkToFile, Plant::LinkToFolder, Plant::Dangling, Plant::Loop, Plant::HardLink, Plant::Fifo, Plant::None};

const char* plant_name(Plant p) {
    switch (p) {
        case Plant::LinkToFile: return "a link to a victim file";
        case Plant::LinkToFolder: return "a link to a victim folder";
        case Plant::Dangling: return "a dangling link";
        case Plant::Loop: return "a link loop";
        case Plant::HardLink: return "a hard link to a victim file";
        case Plant::Fifo: return "a FIFO";
        case Plant::None: return "nothing";
    }
    return "?";
}

void plant(Plant p, const fs::path& at, const fs::path& victim_file, const fs::path& victim_dir) {
    fs::create_directories(at.parent_path());
    switch (p) {
        case Plant::LinkToFile: fs::create_symlink(victim_file, at); break;
        case Plant::LinkToFolder: fs::create_directory_symlink(victim_dir, at); break;
        case Plant::Dangling: fs::create_symlink(victim_dir / "not-there", at); break;
        case Plant::Loop: fs::create_symlink(at.filename(), at); break;
        case Plant::HardLink: fs::create_hard_link(victim_file, at); break;
        case Plant::Fifo: ASSERT_EQ(::mkfifo(at.c_str(), 0644), 0); break;
        case Plant::None: break;
    }
}

// Every file under `dir`, with its bytes (links as "-> target").
std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
        const auto st = it->symlink_status();
        const std::string rel = fs::relative(it->path(), dir).string();
        if (fs::is_symlink(st)) files[rel] = "-> " + fs::read_symlink(it->path()).string();
        else if (fs::is_regular_file(st)) files[rel] = read(it->path());
        else if (fs::is_directory(st)) files[rel + "/"] = "";
    }
    return files;
}

}  // namespace

// grade's own writes: OUT/students/NAME/EXERCISE/FILE and OUT/FILE. A plant
// at every one of those paths, of every kind: the victims never change, and
// what is written is a real folder or file in the output folder.
TEST(OutputTree, NothingPlantedInTheFolderSendsAWriteElsewhere) {
    const std::vector<std::vector<std::string>> paths = {
        {"gradebook.csv"}, {"skipped.csv"}, {"gradebook.json"}, {"students"}, {"students", "ann"},
        {"students", "ann", "01-ray-casting"}, {"students", "ann", "01-ray-casting", "spheres-yours.png"},
        {"students", "ann", "01-ray-casting", "report.txt"}, {"students", "ann", "01-ray-casting", ".report.tmp-x.txt"}};
    // The victims live through every case, and every case must leave them
    // as they were.
    TempDir shared;
    const fs::path victims = shared / "class";
    write(victims / "bob" / "01.glsl", "bob's submission\n");
    write(victims / "bob" / "deep" / "keep.txt", "keep\n");
    int cases = 0;
    for (const auto& path : paths)
        for (Plant p : kPlants) {
            SCOPED_TRACE(std::string(plant_name(p)) + " at " + path.back() + " (" + std::to_string(path.size()) + " deep)");
            TempDir tmp;
            const fs::path out = tmp / "out";
            fs::create_directories(out);
            fs::path at = out;
            for (const auto& c : path) at /= c;
            plant(p, at, victims / "bob" / "01.glsl", victims / "bob");
            if (HasFatalFailure()) return;
            const auto before = snapshot(victims);
            // The victim is also an input of the run, as every submission is.
            whitted::Inputs inputs;  // each case a run of its own
            inputs.note(victims / "bob" / "01.glsl", "submission");

            bool refused = false;
            try {
                const bool file_at_end = path.size() == 1 || path.back().find('.') != std::string::npos;
                whitted::OutputTree folder = whitted::OutputTree::open(out, "--out", inputs);
                for (std::size_t k = 0; k + (file_at_end ? 1 : 0) < path.size(); ++k) folder = folder.folder(path[k]);
                const std::string name = file_at_end ? path.back() : "report.txt";
                folder.write_file(name, "written\n", "output");
                // What was written is where it was asked to be, as a real file.
                fs::path written = out;
                for (std::size_t k = 0; k + (file_at_end ? 1 : 0) < path.size(); ++k) written /= path[k];
                written /= name;
                EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(written))) << written;
                EXPECT_EQ(read(written), "written\n");
            } catch (const whitted::Error& e) {
                // Refusing is allowed (an input in the way); writing elsewhere is not.
                // Refusing is allowed only where a folder belongs and a file
                // stands (never deleted: it is not the grader's); a hard link
                // at a file's name is replaced, the input keeping its own name.
                refused = true;
                const bool file_at_end = path.size() == 1 || path.back().find('.') != std::string::npos;
                EXPECT_TRUE(!file_at_end && (p == Plant::HardLink || p == Plant::Fifo)) << e.what();
                EXPECT_TRUE(contains(e.what(), "where this output folder belongs")) << e.what();
            }
            EXPECT_EQ(snapshot(victims), before) << "a victim changed";
            (void)refused;
            ++cases;
        }
    EXPECT_EQ(cases, 63);
}

// The name an input was read by is never renamed over, even when the file
// has other names too: that input's path would then hold an output.
TEST(OutputTree, TheNameAnInputWasReadByIsRefused) {
    whitted::Inputs inputs;
    TempDir tmp;
    write(tmp / "out" / "report.txt", "the student's shader\n");
    fs::create_hard_link(tmp / "out" / "report.txt", tmp / "second-name.glsl");
    (void)inputs.read(tmp / "out" / "report.txt", "shader", 1000);
    const whitted::OutputTree out = whitted::OutputTree::open(tmp / "out", "--out", inputs);
    try {
        out.write_file("report.txt", "a report\n", "report");
        FAIL() << "replaced the input";
    } catch (const whitted::InputError& e) {
        EXPECT_TRUE(contains(e.what(), "an input of this command")) << e.what();
    }
    EXPECT_EQ(read(tmp / "out" / "report.txt"), "the student's shader\n");
    // Another name of the same file, in the folder: replaced, the input whole.
    fs::create_hard_link(tmp / "out" / "report.txt", tmp / "out" / "copy.txt");
    out.write_file("copy.txt", "a report\n", "report");
    EXPECT_EQ(read(tmp / "out" / "copy.txt"), "a report\n");
    EXPECT_EQ(read(tmp / "out" / "report.txt"), "the student's shader\n");
}

TEST(OutputTree, AFileWhereAFolderBelongsIsNamedAndNothingIsWritten) {
    whitted::Inputs inputs;
    TempDir tmp;
    write(tmp / "out" / "students", "a file\n");
    const whitted::OutputTree root = whitted::OutputTree::open(tmp / "out", "--out", inputs);
    try {
        (void)root.folder("students");
        FAIL() << "no error";
    } catch (const whitted::InputError& e) {
        EXPECT_TRUE(contains(e.what(), "a file is where this output folder belongs")) << e.what();
    }
    EXPECT_EQ(read(tmp / "out" / "students"), "a file\n");
    EXPECT_THROW(root.write_file("../escape", "x", "output"), whitted::Error);
    EXPECT_THROW(root.write_file("", "x", "output"), whitted::Error);
    EXPECT_FALSE(fs::exists(tmp / "escape"));
}

TEST(OutputTree, AWriterThatFailsLeavesNoTemporaryFile) {
    whitted::Inputs inputs;
    TempDir tmp;
    const whitted::OutputTree root = whitted::OutputTree::open(tmp / "out", "--out", inputs);
    write(tmp / "out" / "kept.txt", "old\n");
    EXPECT_THROW(root.write_with("kept.txt", "output", [](const fs::path&) { throw whitted::EnvironmentError({.reason = "disk full"}); }),
                 whitted::EnvironmentError);
    EXPECT_EQ(read(tmp / "out" / "kept.txt"), "old\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(tmp / "out"), fs::directory_iterator()), 1);
}

// ---- includes ----

namespace {

constexpr const char* kSecret = "SECRET-8c1f marker words";

TEST(IncludeLines, AnIncludeErrorNamesItsFileAndLineAsFields) {
    TempDir tmp;
    write(tmp / "a.glsl", "void f();\n#include b.glsl\n");
    whitted::Inputs inputs;
    try {
        (void)whitted::gl::assemble_shader(tmp / "a.glsl", "", inputs);
        FAIL() << "a malformed #include was accepted";
    } catch (const whitted::InputError& e) {
        EXPECT_EQ(e.detail().subject, whitted::display_path(tmp / "a.glsl"));
        EXPECT_EQ(e.detail().line, 2u);
        EXPECT_EQ(e.detail().reason, "malformed #include");
        EXPECT_EQ(e.detail().fix, "write #include \"file.glsl\"");
        EXPECT_EQ(e.what(), whitted::display_path(tmp / "a.glsl") + ":2: malformed #include; write #include \"file.glsl\"");
    }
}

// A student's file of 200 KB lines: the include parser was std::regex,
// which recursed once a character and crashed (stack overflow). The forms
// of an #include, each read as the old pattern read it, and a CRLF line.
TEST(IncludeLines, HugeLinesAreRefusedWithAReasonAndEveryFormIsReadAsBefore) {
    TempDir tmp;
    auto reason = [&](const std::string& text) -> std::string {
        write(tmp / "a.glsl", text);
        write(tmp / "b.glsl", "float b_included;\n");
        whitted::Inputs inputs;
        try {
            const auto src = whitted::gl::assemble_shader(tmp / "a.glsl", "", inputs);
            return contains(src.text, "b_included") ? "included" : "not an include";
        } catch (const whitted::InputError& e) {
            return e.detail().reason;
        }
    };
    const std::string huge(200000, 'a');
    EXPECT_EQ(reason("#include \"" + huge + "\"\n"), "the #include names a file of 200000 characters");
    EXPECT_EQ(reason("#include " + huge + "\n"), "malformed #include");
    EXPECT_EQ(reason("// " + huge + "\n"), "not an include");
    EXPECT_EQ(reason("#include \"b.glsl\"\n"), "included");
    EXPECT_EQ(reason("  #  include   \"b.glsl\"   // the helper\n"), "included");
    EXPECT_EQ(reason("#include \"b.glsl\"\r\n"), "included") << "a CRLF line";
    EXPECT_EQ(reason("#include \"b.glsl\" x\n"), "malformed #include");
    EXPECT_EQ(reason("#include \"\"\n"), "malformed #include");
    EXPECT_EQ(reason("#include <b.glsl>\n"), "malformed #include");
    EXPECT_EQ(reason("#includeb.glsl\n"), "malformed #include");
    EXPECT_EQ(reason("#define include\n"), "not an include");
}

// The refusal of `include` from a student's file under an include root, or
// "" when it was allowed.
std::string include_result(const fs::path& student_dir, const std::string& include, const fs::path& root) {
    write(student_dir / "01.glsl", "#include \"" + include + "\"\nvoid main() {}\n");
    whitted::Inputs inputs;
    try {
        const auto src = whitted::gl::assemble_shader(student_dir / "01.glsl", "", inputs, "#version 330 core", {}, root);
        EXPECT_FALSE(contains(src.text, "SECRET-8c1f")) << include;
        return "";
    } catch (const whitted::Error& e) {
        return e.what();
    }
}

}  // namespace

TEST(Includes, ASubmissionReachesOnlyItsFolderAndTheLibrary) {
    whitted::Inputs inputs;
    TempDir tmp;
    const fs::path cls = tmp / "class", ann = cls / "ann";
    write(tmp / "secret.txt", std::string(kSecret) + "\n");
    write(cls / "secret.txt", std::string(kSecret) + "\n");
    write(cls / "bob" / "01.glsl", std::string(kSecret) + "\n");
    write(ann / "helpers" / "ok.glsl", "// ann's own helper\n");
    write(ann / "helpers" / "chain.glsl", "#include \"../../bob/01.glsl\"\n");
    fs::create_directories(ann / "links");
    fs::create_symlink(tmp / "secret.txt", ann / "links" / "out.glsl");
    fs::create_directory_symlink(cls / "bob", ann / "links" / "bob");
    fs::create_symlink(ann / "links" / "loop.glsl", ann / "links" / "loop.glsl");

    const std::vector<std::string> allowed = {"helpers/ok.glsl", "./helpers/ok.glsl", "helpers/../helpers/ok.glsl",
                                              "lib/scene.glsl", "lib/prelude.glsl", "whitted.frag.glsl"};
    for (const auto& inc : allowed) EXPECT_EQ(include_result(ann, inc, ann), "") << inc;

    std::vector<std::string> refused = {"../secret.txt", "../../secret.txt", "../bob/01.glsl", (tmp / "secret.txt").string(),
                                        "/etc/passwd", "lib/../../../secret.txt", "links/out.glsl", "links/bob/01.glsl",
                                        "helpers/chain.glsl", "helpers/../../bob/01.glsl", "../ann/../bob/01.glsl",
                                        "lib/../../../../../../../../etc/hostname"};
    // Generated: every depth of "../" towards each secret, and through the library.
    for (int up = 1; up <= 8; ++up) {
        std::string dots;
        for (int k = 0; k < up; ++k) dots += "../";
        for (const char* target : {"secret.txt", "bob/01.glsl", "class/secret.txt", "class/bob/01.glsl"}) {
            refused.push_back(dots + target);
            refused.push_back("lib/" + dots + target);
            refused.push_back("./" + dots + target);
        }
    }
    int n = 0;
    for (const auto& inc : refused) {
        const std::string why = include_result(ann, inc, ann);
        if (why.empty()) {
            // Some "../" depths do not exist at all: allowed only when they name nothing outside.
            std::error_code ec;
            EXPECT_FALSE(fs::exists(ann / inc, ec)) << inc << " was allowed";
            continue;
        }
        ++n;
        EXPECT_FALSE(contains(why, "SECRET-8c1f")) << inc << ": " << why;
        EXPECT_TRUE(contains(why, "01.glsl:1") || contains(why, "chain.glsl:1")) << inc << ": " << why;
        const bool outside = contains(why, "outside your folder and the tracer's library");
        const bool missing = contains(why, "no such shader");
        EXPECT_TRUE(outside || missing) << inc << ": " << why;
    }
    EXPECT_GE(n, 60);
    // A link loop inside the folder is named as one, not read.
    EXPECT_TRUE(contains(include_result(ann, "links/loop.glsl", ann), "symbolic links")) << include_result(ann, "links/loop.glsl", ann);
    // A student named by a file owns nothing but the file: even a sibling is
    // out, and a prank sibling named like a library file is not read.
    write(cls / "carol-helper.glsl", "// in the class folder\n");
    EXPECT_TRUE(contains(include_result(cls / "tmpdir", "../carol-helper.glsl", cls / "tmpdir" / "01.glsl"), "outside your folder"));
    write(cls / "files" / "whitted.frag.glsl", std::string(kSecret) + "\n");
    write(cls / "files" / "lib" / "scene.glsl", std::string(kSecret) + "\n");
    EXPECT_EQ(include_result(cls / "files", "whitted.frag.glsl", cls / "files" / "01.glsl"), "");
    EXPECT_EQ(include_result(cls / "files", "lib/scene.glsl", cls / "files" / "01.glsl"), "");
    // A folder's own file of a library name is the one meant; one outside
    // the folder is refused, never swapped for the library's.
    write(ann / "lib" / "noise.glsl", "// ann's\n");
    EXPECT_EQ(include_result(ann, "lib/noise.glsl", ann), "");
    write(cls / "whitted.frag.glsl", std::string(kSecret) + "\n");
    EXPECT_TRUE(contains(include_result(ann, "../whitted.frag.glsl", ann), "outside your folder"));
    // Without a root (render, view: the user's own files), anything goes.
    write(ann / "free.glsl", "#include \"../secret.txt\"\n");
    EXPECT_TRUE(contains(whitted::gl::assemble_shader(ann / "free.glsl", "", inputs).text, "SECRET-8c1f"));
}

// A one-line `#include "exercises/solutions/03-shadows.glsl"` passed the
// check (and so `grade` and `serve`): the solutions lie in the library.
TEST(Includes, ASubmissionCannotIncludeAnExercisesSolution) {
    TempDir tmp;
    const fs::path ann = tmp / "class" / "ann";
    const fs::path library = fs::canonical(whitted::shader_dir());
    const fs::path solutions = library / "exercises" / "solutions";
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(solutions))
        if (e.path().extension() == ".glsl") names.push_back(e.path().filename().string());
    ASSERT_GE(names.size(), 8u);
    write(ann / "x.glsl", "// ann's\n");
    fs::create_directory_symlink(solutions, ann / "answers");
    int n = 0;
    for (const auto& name : names) {
        fs::create_symlink(solutions / name, ann / ("link-" + name));
        write(ann / "chain" / name, "#include \"exercises/solutions/" + name + "\"\n");
        const std::vector<std::string> forms = {
            "exercises/solutions/" + name, "./exercises/solutions/" + name, "lib/../exercises/solutions/" + name,
            "exercises/../exercises/solutions/" + name, "exercises/solutions/./" + name, (solutions / name).string(),
            "link-" + name, "answers/" + name, "chain/" + name};
        for (const auto& inc : forms) {
            const std::string why = include_result(ann, inc, ann);
            ++n;
            const bool solution = contains(why, "names an exercise's solution");
            const bool outside = contains(why, "outside your folder and the tracer's library");
            EXPECT_TRUE(solution || outside) << inc << ": " << (why.empty() ? "allowed" : why);
            // The library's own names are refused as solutions, saying which line asked.
            if (inc.rfind("link-", 0) != 0 && inc.rfind("answers/", 0) != 0 && inc.rfind("chain/", 0) != 0 && inc[0] != '/') {
                EXPECT_TRUE(solution) << inc << ": " << why;
            }
            EXPECT_TRUE(contains(why, "01.glsl:1") || contains(why, name + ":1")) << inc << ": " << why;
        }
    }
    EXPECT_GE(n, 72);
    // The rest of the library stays open, and without a root (render, view) so do the solutions.
    EXPECT_EQ(include_result(ann, "lib/scene.glsl", ann), "");
    EXPECT_EQ(include_result(ann, "x.glsl", ann), "");
    whitted::Inputs inputs;
    write(ann / "free.glsl", "#include \"exercises/solutions/03-shadows.glsl\"\n");
    EXPECT_NO_THROW(whitted::gl::assemble_shader(ann / "free.glsl", "", inputs));
}

// ---- the walk of a class folder ----

TEST(Walk, EveryEntryIsGradedOrSkippedWithAReason) {
    whitted::Inputs inputs;
    TempDir tmp;
    const fs::path cls = tmp / "class";
    const auto names = hostile_names(300);
    for (const auto& name : names) write(cls / name / "01.glsl", "// " + name + "\n");
    write(cls / "hid" / ".git" / "config", "x\n");
    write(cls / "hid" / ".DS_Store", "x\n");
    write(cls / "hid" / "01.glsl", "x\n");
    write(cls / ".hidden-top" / "01.glsl", "x\n");
    fs::create_directories(cls / "links");
    fs::create_symlink(tmp / "elsewhere.glsl", cls / "links" / "01.glsl");
    fs::create_directory_symlink(tmp.path(), cls / "links" / "up");
    ASSERT_EQ(::mkfifo((cls / "links" / "pipe.glsl").c_str(), 0644), 0);
    {
        const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
        sockaddr_un addr{};
        addr.sun_family = AF_UNIX;
        const std::string sp = (cls / "links" / "sock").string();
        ASSERT_LT(sp.size(), sizeof addr.sun_path);
        std::copy(sp.begin(), sp.end(), addr.sun_path);
        ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
        ::close(s);
    }
    fs::path deep = cls / "deep";
    for (int k = 0; k < 200; ++k) deep /= "d";
    write(deep / "01.glsl", "x\n");
    fs::create_symlink(tmp / "elsewhere", cls / "toplink");

    const auto exercises = whitted::classroom::load_exercises(fs::path(WHITTED_SOURCE_DIR) / "shaders" / "exercises" / "exercises.json", inputs);
    const auto list = whitted::classroom::find_submissions(cls, exercises, {}, nullptr, std::nullopt);

    std::set<std::string> graded, skipped;
    for (const auto& s : list.submissions) graded.insert(s.relative);
    std::map<std::string, std::string> reason;
    for (const auto& k : list.skipped) {
        skipped.insert(k.relative);
        reason[k.relative] = k.reason;
        EXPECT_FALSE(k.reason.empty()) << k.relative;
    }
    // Each hostile name is a student with its row.
    for (const auto& name : names) EXPECT_TRUE(graded.count(name + "/01.glsl")) << whitted::printable(name);
    EXPECT_TRUE(graded.count("hid/01.glsl"));
    EXPECT_TRUE(contains(reason["hid/.git/"], "hidden folder"));
    EXPECT_TRUE(contains(reason["hid/.DS_Store"], "hidden file"));
    EXPECT_TRUE(contains(reason[".hidden-top/"], "hidden folder"));
    EXPECT_TRUE(contains(reason["links/01.glsl"], "symbolic link"));
    EXPECT_TRUE(contains(reason["links/up"], "symbolic link"));
    EXPECT_TRUE(contains(reason["links/pipe.glsl"], "named pipe"));
    EXPECT_TRUE(contains(reason["links/sock"], "socket"));
    EXPECT_TRUE(contains(reason["toplink"], "symbolic link"));
    // The deep tree: one row, at the depth where reading stopped.
    std::vector<std::string> deep_rows;
    for (const auto& k : list.skipped)
        if (k.relative.rfind("deep/", 0) == 0) deep_rows.push_back(k.relative + ": " + k.reason);
    ASSERT_EQ(deep_rows.size(), 2u) << "the too-deep folder, and the student folder with nothing to check";
    EXPECT_TRUE(contains(deep_rows[0], "deep/: nothing to check")) << deep_rows[0];
    std::string sixteen = "deep/";
    for (int k = 0; k < 16; ++k) sixteen += "d/";
    EXPECT_EQ(deep_rows[1], sixteen + ": a folder more than 16 levels deep; not read");
    // Nothing else: every regular file readable is in one of the two lists.
    std::size_t regular = 0;
    for (auto it = fs::recursive_directory_iterator(cls); it != fs::recursive_directory_iterator(); ++it) {
        const std::string rel = fs::relative(it->path(), cls).string();
        if (rel.find("/.") != std::string::npos || rel[0] == '.' || rel.rfind("deep/", 0) == 0) {
            if (it->is_directory() && !it->is_symlink()) it.disable_recursion_pending();
            continue;
        }
        if (!fs::is_regular_file(it->symlink_status())) continue;
        ++regular;
        EXPECT_TRUE(graded.count(rel) || skipped.count(rel)) << whitted::printable(rel);
    }
    EXPECT_EQ(regular, names.size() + 1);
    std::set<std::string> students(list.students.begin(), list.students.end());
    for (const auto& name : names) EXPECT_TRUE(students.count(name)) << whitted::printable(name);
}

// An unreadable folder in one student's folder is that student's row, not
// the end of the run. Root reads anything: the walk then runs in a child
// process as nobody.
TEST(Walk, AnUnreadableFolderIsARowAndTheOthersAreGraded) {
    whitted::Inputs inputs;
    TempDir tmp;
    const fs::path cls = tmp / "class";
    write(cls / "ann" / "01.glsl", "x\n");
    write(cls / "bob" / "01.glsl", "x\n");
    write(cls / "bob" / "locked" / "02.glsl", "x\n");
    for (const fs::path& p : {tmp.path(), cls, cls / "ann", cls / "bob"}) fs::permissions(p, fs::perms(0755));
    for (const fs::path& p : {cls / "ann" / "01.glsl", cls / "bob" / "01.glsl"}) fs::permissions(p, fs::perms(0644));
    fs::permissions(cls / "bob" / "locked", fs::perms::none);
    const auto exercises = whitted::classroom::load_exercises(fs::path(WHITTED_SOURCE_DIR) / "shaders" / "exercises" / "exercises.json", inputs);
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::close(fds[0]);
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) _exit(3);
        std::string out;
        try {
            const auto list = whitted::classroom::find_submissions(cls, exercises, {}, nullptr, std::nullopt);
            for (const auto& sub : list.submissions) out += "graded " + sub.relative + "\n";
            for (const auto& k : list.skipped) out += "skipped " + k.relative + ": " + k.reason + "\n";
        } catch (const std::exception& e) {
            out = std::string("threw ") + e.what();
        }
        (void)!::write(fds[1], out.data(), out.size());
        _exit(0);
    }
    ::close(fds[1]);
    std::string got;
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    fs::permissions(cls / "bob" / "locked", fs::perms(0755));
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child could not drop to nobody";
    EXPECT_TRUE(contains(got, "graded ann/01.glsl\n")) << got;
    EXPECT_TRUE(contains(got, "graded bob/01.glsl\n")) << got;
    EXPECT_TRUE(contains(got, "skipped bob/locked/: cannot read the folder: Permission denied\n")) << got;
}

// Undefined behaviour that llvmpipe forgives is named, in code, never in
// comments, at its line.
TEST(Lint, EveryPercentInCodeIsNamedAtItsLine) {
    using whitted::classroom::undefined_behaviour;
    const std::string text = "// a % in a comment\nint a = c % 2;\n/* and % here\n % */ int b = (x + y) %2;\nint c = 7;\n";
    const auto w = undefined_behaviour("mine.glsl", text).notes;
    ASSERT_EQ(w.size(), 2u);
    EXPECT_EQ(w[0].rfind("mine.glsl:2: `%` is undefined in GLSL when an operand is negative", 0), 0u) << w[0];
    EXPECT_EQ(w[1].rfind("mine.glsl:4: ", 0), 0u) << w[1];
    EXPECT_TRUE(undefined_behaviour("mine.glsl", text).errors.empty());
    EXPECT_TRUE(undefined_behaviour("mine.glsl", "int p = c & 1; // %\n").notes.empty());
}

// A local read before it is given a value on every path to the read fails
// the check, named where it is read; a read under a condition is a NOTE; a
// write, a swizzle or an argument (an out parameter) first says nothing.
TEST(Lint, AVariableReadBeforeItHasAValueIsNamed) {
    using whitted::classroom::undefined_behaviour;
    const auto one = [](const std::string& body) { return undefined_behaviour("mine.glsl", "void f() {\n" + body + "}\n"); };
    for (const char* read : {"    vec3 sum;\n    sum += c;\n", "    int n;\n    n++;\n", "    float x;\n    return x;\n",
                             "    float x;\n    y = 2.0 * x;\n", "    int k;\n    ++k;\n",
                             "    vec3 sum;\n    for (int a = 0; a < aa; ++a) {\n        sum += s(a);\n    }\n",
                             "    vec3 sum;\n    for (int a = 0; a < aa; ++a) sum += s(a);\n",
                             "    float p;\n    while (k < 4) { { q = p + 1.0; } p = q; }\n",
                             "    vec3 sum;\n    if (ok) {\n        t = 1.0;\n    }\n    sum *= 2.0;\n",
                             "    vec3 c;\n    while (k > 0) {\n        if (hit) c += a; else c += b;\n    }\n    return c;\n"}) {
        const auto u = one(read);
        ASSERT_EQ(u.errors.size(), 1u) << read;
        EXPECT_TRUE(u.notes.empty()) << read;
        EXPECT_EQ(u.errors[0].rfind("mine.glsl:", 0), 0u) << u.errors[0];
        EXPECT_TRUE(contains(u.errors[0], "is read before it is given a value (declared at line 2")) << u.errors[0];
    }
    EXPECT_EQ(one("    vec3 sum;\n    sum += c;\n").errors[0].rfind("mine.glsl:3: `sum` (in f()) is read", 0), 0u);
    EXPECT_EQ(one("    vec3 sum;\n    if (ok) {\n        t = 1.0;\n    }\n    sum *= 2.0;\n").errors[0].rfind("mine.glsl:6: ", 0), 0u);
    // Under a condition: it may run after a write (a loop's later turn), so a NOTE.
    for (const char* maybe : {"    float p;\n    for (int i = 0; i < 4; ++i) {\n        if (i > 0) q += p;\n        p = q;\n    }\n",
                              "    float p;\n    for (int i = 0; i < 4; ++i) {\n        if (i > 0) {\n            q += p;\n        }\n        p = q;\n    }\n",
                              "    float p;\n    for (int i = 0; i < 4; ++i) {\n        q = i > 0 ? p : 0.0;\n        p = q;\n    }\n",
                              "    float p;\n    for (int i = 0; i < 4; ++i) {\n        if (i > 0 && p > q) break;\n        p = q;\n    }\n",
                              "    float p;\n    for (int i = 0; i < 4; ++i) {\n        if (i == 0) q = 1.0; else q += p;\n        p = q;\n    }\n",
                              "    float p;\n    switch (i) {\n    case 1: q = p; break;\n    }\n    p = q;\n"}) {
        const auto u = one(maybe);
        EXPECT_TRUE(u.errors.empty()) << maybe << (u.errors.empty() ? "" : u.errors[0]);
        ASSERT_EQ(u.notes.size(), 1u) << maybe;
        EXPECT_TRUE(contains(u.notes[0], "may be read before it is given a value")) << u.notes[0];
    }
    for (const char* fine : {"    vec3 sum;\n    sum = vec3(0.0);\n    sum += c;\n", "    float t;\n    vec3 p;\n    hit(ray, 1.0, t, p);\n",
                             "    vec3 v;\n    v.x = 1.0;\n", "    float a = 0.0;\n    a += 1.0;\n", "    // float x;\n    x += 1;\n",
                             "    float t;\n    if (hit(ray, t)) return t;\n", "    float t;\n    if (a < hit.t) t = a;\n"}) {
        const auto u = one(fine);
        EXPECT_TRUE(u.errors.empty() && u.notes.empty()) << fine;
    }
    // Globals are not followed (the stubs declare their stacks there).
    const auto global = undefined_behaviour("mine.glsl", "int top;\nvoid f() { top += 1; }\n");
    EXPECT_TRUE(global.errors.empty() && global.notes.empty());
}

// No right solution of the project's three sets, nor a reference solution,
// is told of a read before a value: the lint names only reads.
TEST(Lint, NoRightSolutionIsToldOfAnUninitialisedRead) {
    const fs::path source = WHITTED_SOURCE_DIR;
    std::vector<fs::path> files;
    for (const char* set : {"submissions", "independent", "independent2", "independent3", "independent4"})
        for (const auto& e : fs::recursive_directory_iterator(source / "tests" / "exercises" / set))
            if (e.path().extension() == ".glsl" && e.path().filename().string().find("right-") != std::string::npos)
                files.push_back(e.path());
    for (const auto& e : fs::directory_iterator(source / "shaders" / "exercises" / "solutions")) files.push_back(e.path());
    ASSERT_GT(files.size(), 60u);
    for (const auto& f : files) {
        std::ifstream in(f);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto u = whitted::classroom::undefined_behaviour(f.filename(), text);
        EXPECT_TRUE(u.errors.empty()) << f << ": " << u.errors.front();
        for (const auto& w : u.notes) EXPECT_FALSE(contains(w, "before it is given a value")) << f << ": " << w;
    }
}

// A hostile file (a megabyte of declarations and `%`) is scanned in linear
// time and gets bounded lists.
TEST(Lint, AHugeFileGetsABoundedListQuickly) {
    std::string text = "void f() {\n";
    while (text.size() < (1u << 20)) text += "    float a; a += 1.0; int b = c % 2;\n";
    text += "}\n";
    const auto start = std::chrono::steady_clock::now();
    const auto u = whitted::classroom::undefined_behaviour("big.glsl", text);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
    ASSERT_EQ(u.notes.size(), 21u);
    EXPECT_TRUE(contains(u.notes.back(), "more like these")) << u.notes.back();
    ASSERT_EQ(u.errors.size(), 21u);
    EXPECT_TRUE(contains(u.errors.back(), "more like these")) << u.errors.back();
}

// The checker's programs check every index into an array the student's
// lines declare, on the line it was on; declarations, members, comments,
// other arrays and the library's lines are left alone.
TEST(IndexChecks, EveryIndexIntoAStudentsArrayIsCheckedOnItsLine) {
    whitted::Inputs inputs;
    TempDir tmp;
    const std::vector<std::string> in = {
        "vec3 stack[4];",
        "int idx[3], top = 0;",
        "void f(float a[2]) {",
        "    stack[top] = vec3(1.0);",
        "    float w[2] = float[2](1.0, 2.0);",
        "    x = w[i] + stack[idx[j]].x + other[1];",
        "    // stack[99] in a comment",
        "    hit.stack[3] = 1; /* stack[5] */ stack [ top-1 ] = a[0] * vec3(1.0);",
        "    y = stack[top",
        "        + 1];",
        "    return stack[top];",
        "}"};
    std::string text;
    for (const auto& l : in) text += l + "\n";
    const fs::path file = tmp.path() / "mine.glsl";
    std::ofstream(file) << text;
    const whitted::gl::ShaderSource source = whitted::gl::assemble_shader(file, "", inputs);
    const std::string out = whitted::gl::with_undefined_checks(source, whitted::shader_dir(), {true, false});
    std::vector<std::string> lines;
    std::istringstream s(out);
    for (std::string l; std::getline(s, l);) lines.push_back(l);
    ASSERT_EQ(lines.size(), in.size() + 1) << out;  // the #version line first
    EXPECT_EQ(lines[1], in[0]);
    EXPECT_EQ(lines[2], in[1]);
    EXPECT_EQ(lines[3], in[2]);
    EXPECT_EQ(lines[4], "    stack[whitted_index(top, stack.length())] = vec3(1.0);");
    EXPECT_EQ(lines[5], in[4]);
    EXPECT_EQ(lines[6], "    x = w[whitted_index(i, w.length())] + stack[whitted_index(idx[whitted_index(j, idx.length())], stack.length())].x + other[1];");
    EXPECT_EQ(lines[7], in[6]);
    EXPECT_EQ(lines[8], "    hit.stack[3] = 1; /* stack[5] */ stack [whitted_index( top-1 , stack.length())] = a[whitted_index(0, a.length())] * vec3(1.0);");
    EXPECT_EQ(lines[9], in[8]) << "an index whose ] is on another line is left alone";
    EXPECT_EQ(lines[11], "    return stack[whitted_index(top, stack.length())];");
    // A file with no arrays, and the library's own lines, come back as they were.
    std::ofstream(file) << "void g() { scene.spheres[2]; }\n";
    const whitted::gl::ShaderSource plain = whitted::gl::assemble_shader(file, "", inputs);
    EXPECT_EQ(whitted::gl::with_undefined_checks(plain, whitted::shader_dir()), plain.text);
    const whitted::gl::ShaderSource tracer = whitted::gl::assemble_shader(whitted::shader_dir() / "whitted.frag.glsl", "", inputs);
    EXPECT_EQ(whitted::gl::with_undefined_checks(tracer, whitted::shader_dir()), tracer.text);
}

// Every `a % b` of the student's lines becomes whitted_mod(a, b) with its
// operands as C binds them (the `%` itself becomes the comma); a `%=` and
// comments are left alone.
TEST(IndexChecks, EveryModuloOfTheStudentsIsCheckedAsCBindsIt) {
    whitted::Inputs inputs;
    TempDir tmp;
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"int p = c % 2;", "int p = whitted_mod(c , 2);"},
        {"int p = (cx + cz) % 2 == 1 ? a : b;", "int p = whitted_mod((cx + cz) , 2) == 1 ? a : b;"},
        {"int p = a + b % c;", "int p = a + whitted_mod(b , c);"},
        {"int p = a * b % c;", "int p = whitted_mod(a * b , c);"},
        {"int p = a % b * c;", "int p = whitted_mod(a , b) * c;"},
        {"int p = a % b % c;", "int p = whitted_mod(whitted_mod(a , b) , c);"},
        {"int p = -a % -b;", "int p = whitted_mod(-a , -b);"},
        {"int p = x - a % 2;", "int p = x - whitted_mod(a , 2);"},
        {"int p = int(floor(v.x)) % 2 + s.cells[k].n % 3;", "int p = whitted_mod(int(floor(v.x)) , 2) + whitted_mod(s.cells[k].n , 3);"},
        {"int p = ivec2(q) % 2u;", "int p = whitted_mod(ivec2(q) , 2u);"},
        {"p %= 2; // a % in a comment", "p %= 2; // a % in a comment"},
    };
    std::string text;
    for (const auto& c : cases) text += c.first + "\n";
    const fs::path file = tmp.path() / "mine.glsl";
    std::ofstream(file) << text;
    const whitted::gl::ShaderSource source = whitted::gl::assemble_shader(file, "", inputs);
    std::istringstream s(whitted::gl::with_undefined_checks(source, whitted::shader_dir()));
    std::vector<std::string> lines;
    for (std::string l; std::getline(s, l);) lines.push_back(l);
    ASSERT_EQ(lines.size(), cases.size() + 1);
    for (std::size_t k = 0; k < cases.size(); ++k) EXPECT_EQ(lines[k + 1], cases[k].second) << cases[k].first;
}

// A hostile file, a megabyte line of indices and `%`, is rewritten in
// bounded time: at most 256 of each a line.
TEST(IndexChecks, AHugeLineIsRewrittenQuickly) {
    whitted::Inputs inputs;
    TempDir tmp;
    std::string line = "float a[2]; void f() { x = ";
    while (line.size() < (1u << 20)) line += "a[0] % 2 + ";
    line += "0; }\n";
    const fs::path file = tmp.path() / "big.glsl";
    std::ofstream(file) << line;
    const whitted::gl::ShaderSource source = whitted::gl::assemble_shader(file, "", inputs);
    const auto start = std::chrono::steady_clock::now();
    const std::string out = whitted::gl::with_undefined_checks(source, whitted::shader_dir());
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
    std::size_t indices = 0, mods = 0;
    for (std::size_t at = out.find("whitted_index("); at != std::string::npos; at = out.find("whitted_index(", at + 1)) ++indices;
    for (std::size_t at = out.find("whitted_mod("); at != std::string::npos; at = out.find("whitted_mod(", at + 1)) ++mods;
    EXPECT_EQ(indices, 256u);
    EXPECT_EQ(mods, 256u);
}

TEST(Gradebook, TheFirstLineOfACompileErrorIsItsFirstMessage) {
    using whitted::classroom::first_line;
    EXPECT_EQ(first_line("ann/01.glsl: the shader does not compile:\nann/01.glsl:3:1: error: syntax error\nmore\n"),
              "ann/01.glsl: the shader does not compile: ann/01.glsl:3:1: error: syntax error");
    EXPECT_EQ(first_line("\n  one line  \ntwo"), "one line");
    EXPECT_EQ(first_line("a:\n\n b:\nc\nd"), "a: b: c");
    EXPECT_EQ(first_line(""), "");
}

TEST(Gradebook, RowsEscapeNamesAndTheCountsAddUp) {
    whitted::Inputs inputs;
    const auto exercises = whitted::classroom::load_exercises(fs::path(WHITTED_SOURCE_DIR) / "shaders" / "exercises" / "exercises.json", inputs);
    whitted::classroom::Gradebook book;
    const auto names = hostile_names(200);
    for (std::size_t i = 0; i < names.size(); ++i) {
        whitted::classroom::GradedSubmission g;
        g.submission = {names[i], &exercises[0], "x", names[i] + "/01.glsl", "x"};
        g.result = i % 3 == 0 ? whitted::classroom::GradedSubmission::Result::Pass
                   : i % 3 == 1 ? whitted::classroom::GradedSubmission::Result::Fail
                                : whitted::classroom::GradedSubmission::Result::Error;
        g.total = 5;
        g.passed = g.result == whitted::classroom::GradedSubmission::Result::Pass ? 5 : 2;
        g.failing = "view " + names[i];
        g.first_hint = "line one of " + names[i] + "\nline two";
        book.graded.push_back(g);
        book.students.push_back(names[i]);
    }
    book.skipped.push_back({"=evil", "=evil/notes.txt", "not a .glsl file"});
    const std::string csv = whitted::classroom::gradebook_csv(book);
    const std::string text = whitted::classroom::gradebook_text(book, "out");
    const nlohmann::json j = whitted::classroom::gradebook_json(book);
    EXPECT_TRUE(valid_utf8(csv));
    EXPECT_TRUE(valid_utf8(text));
    EXPECT_NO_THROW((void)j.dump());
    // One line per row: no name breaks a line.
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(names.size() + 1));
    for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(unescape(j["submissions"][i]["student"].get<std::string>()), names[i]);
    EXPECT_FALSE(contains(text, "\x1b")) << "an escape sequence reached the terminal";
    EXPECT_FALSE(contains(text, "\nzed 01-ray-casting PASS")) << "a forged row";
    const auto& c = j["summary"]["counts"];
    EXPECT_EQ(c["entries"], c["graded"].get<int>() + c["skipped"].get<int>());
    EXPECT_EQ(c["graded"], c["passed"].get<int>() + c["failed"].get<int>() + c["errors"].get<int>());
    EXPECT_EQ(c["graded"], 200);
    EXPECT_TRUE(contains(whitted::classroom::skipped_csv(book), "\n\"'=evil\",\"'=evil/notes.txt\",not a .glsl file\n"));
    // The score: passed over total; none for an error.
    EXPECT_TRUE(contains(csv, ",pass,1.000,5,5,")) << csv.substr(0, 400);
    EXPECT_TRUE(contains(csv, ",fail,0.400,2,5,")) << csv.substr(0, 400);
    EXPECT_TRUE(contains(csv, ",error,,,5,")) << csv.substr(0, 400);
}
