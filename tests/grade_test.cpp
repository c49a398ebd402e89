// Grading a class (issue 12): `whitted grade DIR` checks each submission in
// a child process of its own and writes a gradebook; a broken, endless or
// unattributable submission is a row with its reason, never the end of the
// run; SIGINT leaves neither temporary files nor processes. `whitted
// exercise N DIR` makes a student's copy that finds the tracer's library.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/input_file.hpp"
#include "core/paths.hpp"
#include <nlohmann/json.hpp>

#include "classroom/submissions.hpp"
#include "run_whitted.hpp"
#include "temp_dir.hpp"
#include "test_files.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using whitted::test::contains;
using whitted::test::read_file;
using whitted::test::Result;
using whitted::test::TempDir;
using whitted::test::whitted;

const fs::path kSource = WHITTED_SOURCE_DIR;
const fs::path kExercises = kSource / "shaders" / "exercises";

// A right submission, as a student writes it: the exercise's own stages in
// the file (tests/exercises/submissions/). The reference solutions are the
// tracer's own stages, which a student's file may not hand in.
std::string right(const std::string& id) {
    const std::map<std::string, std::string> files = {{"01-ray-casting", "01/right-geometric.glsl"},
                                                      {"02-phong", "02/right-expanded-dot.glsl"}};
    return read_file(kSource / "tests" / "exercises" / "submissions" / files.at(id));
}
// The reference solution as a student might hand it in: its include of the
// tracer in the form that resolves from anywhere ("whitted.frag.glsl").
std::string solution(const std::string& id) {
    std::string text = read_file(kExercises / "solutions" / (id + ".glsl"));
    const std::string from = "#include \"../../", to = "#include \"";
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at)) text.replace(at, from.size(), to);
    return text;
}
std::string stub(const std::string& id) { return read_file(kExercises / (id + ".glsl")); }

// A path as whitted prints it (its one display_path(), core/paths.hpp).
std::string shown(const fs::path& p) { return whitted::display_path(fs::weakly_canonical(p)); }

// Exercise 8's student file with a main() that never ends (its colour is
// never negative; only the time limit stops it).
std::string endless_loop() {
    std::string text = stub("08-antialiasing");
    const auto at = text.find("void main() {");
    EXPECT_NE(at, std::string::npos);
    const auto end = text.find("\n}\n", at);
    return text.substr(0, at) +
           "void main() {\n"
           "    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);\n"
           "    vec3 sum = vec3(0.0);\n"
           "    while (sum.x >= 0.0) sum += trace(primary_ray(vec2(ij) + 0.5), 1.0);\n"
           "    frag_color = vec4(sum, 1.0);\n}\n" +
           text.substr(end + 3);
}

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

json read_json(const fs::path& p) { return json::parse(read_file(p)); }

const json* row(const json& book, const std::string& file) {
    for (const auto& r : book["submissions"])
        if (r["file"] == file) return &r;
    return nullptr;
}

// Files a writer left half-done (OutputFile's ".NAME.tmp-XXXXXX.EXT").
std::vector<std::string> temp_files(const fs::path& dir) {
    std::vector<std::string> found;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (contains(it->path().filename().string(), ".tmp-")) found.push_back(it->path().string());
    return found;
}

// The processes whose command line mentions `part` (the test's own
// temporary directory: every check and render process of the run has it).
std::vector<pid_t> processes_mentioning(const std::string& part) {
    std::vector<pid_t> found;
    std::error_code ec;
    for (fs::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string cmdline = read_file(it->path() / "cmdline");
        for (char& c : cmdline)
            if (c == '\0') c = ' ';
        std::string state = read_file(it->path() / "stat");
        const auto close = state.rfind(')');
        if (close != std::string::npos && close + 2 < state.size() && state[close + 2] == 'Z') continue;  // a zombie is not running
        if (contains(cmdline, part)) found.push_back(static_cast<pid_t>(std::stol(name)));
    }
    return found;
}

// ---- the file names ----

std::vector<whitted::classroom::Exercise> course() {
    whitted::Inputs inputs;
    return whitted::classroom::load_exercises(kExercises / "exercises.json", inputs);
}

TEST(GradeNames, TheRecognisedFormsGiveTheirExercise) {
    const auto ex = course();
    for (const char* name : {"03-shadows.glsl", "3.glsl", "03.glsl", "ex3.glsl", "ex-3.glsl", "Ex_03.glsl", "exercise3.glsl",
                             "exercise-03.glsl", "shadows.glsl", "SHADOWS.GLSL", "3_shadows.glsl"}) {
        const auto m = whitted::classroom::exercise_from_name(name, ex);
        ASSERT_NE(m.exercise, nullptr) << name << ": " << m.why_not;
        EXPECT_EQ(m.exercise->number, 3) << name;
    }
    EXPECT_EQ(whitted::classroom::exercise_from_name("8.glsl", ex).exercise->name, "antialiasing");
}

TEST(GradeNames, OtherNamesAreRefusedWithTheReason) {
    const auto ex = course();
    const auto reason = [&](const char* name) {
        const auto m = whitted::classroom::exercise_from_name(name, ex);
        EXPECT_EQ(m.exercise, nullptr) << name;
        return m.why_not;
    };
    EXPECT_TRUE(contains(reason("my-shader.glsl"), "names recognised are NN-NAME"));
    EXPECT_TRUE(contains(reason("shadows-v2.glsl"), "names recognised"));
    EXPECT_TRUE(contains(reason("03-phong.glsl"), "its number 3 and its name phong disagree (phong is exercise 2)"));
    EXPECT_TRUE(contains(reason("9.glsl"), "exercise 9 is not in the course"));
    EXPECT_TRUE(contains(reason("ex123.glsl"), "names recognised"));
    EXPECT_TRUE(contains(reason("03-shadows.txt"), "not a .glsl file"));
    EXPECT_TRUE(contains(reason("-3.glsl"), "names recognised"));
}

// ---- a class ----

TEST(Grade, AClassOfTwoStudentsGetsAGradebookWithEveryReason) {
    TempDir tmp;
    const fs::path dir = tmp / "class", out = tmp / "book";
    write(dir / "alice" / "01-ray-casting.glsl", right("01-ray-casting"));                    // passes
    write(dir / "alice" / "ex2.glsl", stub("02-phong"));                                       // the stub: fails
    std::string broken = stub("02-phong");
    broken.replace(broken.find("return 0.0;  // TODO"), 20, "return r_dot_v ^ shininess;");
    write(dir / "bob" / "phong.glsl", broken);                                                 // does not compile
    write(dir / "bob" / "lab" / "8.glsl", endless_loop());                                     // never ends
    write(dir / "bob" / "my-shader.glsl", right("01-ray-casting"));                            // no exercise in its name
    write(dir / "bob" / "notes.txt", "done\n");
    write(dir / "carol.glsl", right("01-ray-casting"));                                        // a student's file: no exercise

    // 5 s: room for the right solution under a sanitizer on a loaded machine, where 2 s once ran out.
    const Result r = whitted({"grade", dir.string(), "--out", out.string(), "--jobs", "2", "--timeout", "5"});
    ASSERT_EQ(r.status, 0) << r.out << r.err;

    const json book = read_json(out / "gradebook.json");
    ASSERT_EQ(book["submissions"].size(), 4u) << book.dump(2);
    const json* pass = row(book, "alice/01-ray-casting.glsl");
    ASSERT_TRUE(pass);
    EXPECT_EQ((*pass)["result"], "pass");
    EXPECT_EQ((*pass)["student"], "alice");
    EXPECT_EQ((*pass)["exercise"], 1);
    EXPECT_TRUE((*pass)["check"]["pass"].get<bool>());
    EXPECT_GT((*pass)["seconds"].get<double>(), 0.0);

    const json* fail = row(book, "alice/ex2.glsl");
    ASSERT_TRUE(fail);
    EXPECT_EQ((*fail)["result"], "fail");
    EXPECT_EQ((*fail)["exercise"], 2);
    EXPECT_EQ((*fail)["failing"], (*fail)["check"]["failing"]);
    EXPECT_FALSE((*fail)["first_hint"].get<std::string>().empty());

    const json* broken_row = row(book, "bob/phong.glsl");
    ASSERT_TRUE(broken_row);
    EXPECT_EQ((*broken_row)["result"], "fail");
    EXPECT_TRUE(contains((*broken_row)["first_hint"].get<std::string>(), "does not compile")) << broken_row->dump(2);

    const json* loop = row(book, "bob/lab/8.glsl");
    ASSERT_TRUE(loop);
    EXPECT_EQ((*loop)["result"], "fail");
    EXPECT_EQ((*loop)["exercise"], 8);
    EXPECT_TRUE(contains((*loop)["first_hint"].get<std::string>(), "stopped after 5 s")) << loop->dump(2);

    std::map<std::string, std::string> skipped;
    for (const auto& s : book["skipped"]) skipped[s["file"]] = s["reason"];
    EXPECT_EQ(skipped.size(), 3u) << book["skipped"].dump(2);
    EXPECT_TRUE(contains(skipped["bob/my-shader.glsl"], "names recognised are NN-NAME")) << skipped["bob/my-shader.glsl"];
    EXPECT_EQ(skipped["bob/notes.txt"], "not a .glsl file");
    EXPECT_TRUE(contains(skipped["carol.glsl"], "--exercise N")) << skipped["carol.glsl"];

    const json& students = book["summary"]["students"];
    ASSERT_EQ(students.size(), 3u) << students.dump();
    EXPECT_EQ(students[0], json({{"student", "alice"}, {"passed", 1}, {"failed", 1}, {"errors", 0}, {"total", 2}}));
    EXPECT_EQ(students[1], json({{"student", "bob"}, {"passed", 0}, {"failed", 2}, {"errors", 0}, {"total", 2}}));
    EXPECT_EQ(students[2]["total"], 0);
    const json& exercises = book["summary"]["exercises"];
    ASSERT_EQ(exercises.size(), 3u);
    EXPECT_EQ(exercises[1], json({{"exercise", 2}, {"name", "phong"}, {"passed", 0}, {"failed", 2}, {"errors", 0}, {"total", 2}}));

    // The scores: views and probe functions passed over the exercise's total.
    EXPECT_EQ((*pass)["passed"], (*pass)["total"]);
    EXPECT_DOUBLE_EQ((*pass)["score"].get<double>(), 1.0);
    EXPECT_EQ((*broken_row)["passed"], 0);
    EXPECT_GT((*broken_row)["total"].get<int>(), 1);
    EXPECT_DOUBLE_EQ((*broken_row)["score"].get<double>(), 0.0);
    const json& counts = book["summary"]["counts"];
    EXPECT_EQ(counts, json({{"students", 3}, {"students_graded", 2}, {"entries", 7}, {"graded", 4}, {"skipped", 3},
                            {"passed", 1}, {"failed", 3}, {"errors", 0}}));

    const std::string csv = read_file(out / "gradebook.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "student,exercise,verdict,score,passed,total,failing,first_line,file,report,seconds,notes");
    EXPECT_TRUE(std::regex_search(csv, std::regex("\nalice,01-ray-casting,pass,1.000,([0-9]+),\\1,,,alice/01-ray-casting.glsl,"
                                                  "students/alice/01-ray-casting/report.txt,[0-9.]+,\n")))
        << csv;
    EXPECT_TRUE(contains(csv, "\nalice,02-phong,fail,0.")) << csv;
    EXPECT_TRUE(contains(csv, "\nbob,08-antialiasing,fail,0.000,0,")) << csv;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4) << csv;
    const std::string skipped_list = read_file(out / "skipped.csv");
    EXPECT_TRUE(contains(skipped_list, "student,file,reason\n")) << skipped_list;
    EXPECT_TRUE(contains(skipped_list, "\nbob,bob/notes.txt,not a .glsl file\n")) << skipped_list;
    EXPECT_EQ(std::count(skipped_list.begin(), skipped_list.end(), '\n'), 1 + 3) << skipped_list;

    // Each check's images and report in the student's own folder under students/.
    EXPECT_TRUE(fs::exists(out / "students" / "alice" / "02-phong" / "spheres-yours.png"));
    EXPECT_TRUE(contains(read_file(out / "students" / "alice" / "02-phong" / "report.txt"), "exercise 2"));
    EXPECT_TRUE(contains(read_file(out / "students" / "bob" / "08-antialiasing" / "report.txt"), "stopped after 5 s"));
    EXPECT_TRUE(temp_files(out).empty());
    // The tables on stdout: a failure's first line whole, and where its report is.
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\nalice +01-ray-casting +PASS +1.00 "))) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\n02-phong +0/2\n"))) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\nbob +0/2\n"))) << r.out;
    EXPECT_TRUE(contains(r.out, "does not compile")) << r.out;
    EXPECT_TRUE(contains(r.out, "report: " + shown(out / "students" / "bob" / "02-phong" / "report.txt"))) << r.out;
    EXPECT_TRUE(contains(r.out, "not graded (3):")) << r.out;
    EXPECT_TRUE(contains(r.out, "3 students (2 with a graded row); 7 entries: 4 graded (1 passed, 3 failed, 0 errors), 3 skipped")) << r.out;
    EXPECT_TRUE(processes_mentioning(dir.string()).empty());
}

// A second run into the same folder: what the first left (a report, the
// images) never stands for the second's verdict.
TEST(Grade, ASecondRunLeavesNothingStaleOfTheFirst) {
    TempDir tmp;
    const fs::path dir = tmp / "class", out = tmp / "book";
    write(dir / "ann" / "01.glsl", right("01-ray-casting"));
    Result r = whitted({"grade", dir.string(), "--out", out.string(), "--jobs", "1"});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const fs::path folder = out / "students" / "ann" / "01-ray-casting";
    ASSERT_TRUE(fs::exists(folder / "spheres-yours.png"));
    EXPECT_TRUE(contains(read_file(folder / "report.txt"), "PASS")) << read_file(folder / "report.txt");
    std::string broken = right("01-ray-casting");
    broken += "\nthis is not GLSL\n";
    write(dir / "ann" / "01.glsl", broken);
    r = whitted({"grade", dir.string(), "--out", out.string(), "--jobs", "1"});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_FALSE(fs::exists(folder / "spheres-yours.png")) << "an image of the first run";
    const std::string report = read_file(folder / "report.txt");
    EXPECT_TRUE(contains(report, "FAIL")) << report;
    EXPECT_TRUE(contains(report, "does not compile")) << report;
    EXPECT_EQ((*row(read_json(out / "gradebook.json"), "ann/01.glsl"))["result"], "fail");
}

TEST(Grade, TheManifestMapsFilesAndTheCheckIsKilledAtTheLimit) {
    TempDir tmp;
    const fs::path dir = tmp / "class", out = tmp / "book";
    write(dir / "dora" / "lab-one.glsl", right("01-ray-casting"));
    write(dir / "dora" / "slow.glsl", endless_loop());
    write(dir / "dora" / "helpers" / "util.glsl", "// not a submission\n");
    write(dir / "01" / "gus.glsl", right("01-ray-casting"));  // a folder per exercise, a file per student
    write(dir / "grade.json", R"({ "files": [ { "glob": "*/helpers/*", "ignore": true },
                                              { "glob": "01/*", "exercise": 1, "student": "file" },
                                              { "glob": "*/lab-one.glsl", "exercise": "ray-casting" },
                                              { "glob": "*/slow.glsl", "exercise": 8 } ] })");
    // The student's time limit is far; the whole check's limit stops the
    // endless loop. The limit is one a passing check meets on any machine
    // (under ASan, beside the loop, a check of exercise 1 took over 3 s).
    const Result r = whitted({"grade", dir.string(), "--out", out.string(), "--jobs", "2", "--timeout", "300", "--limit", "15"});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const json book = read_json(out / "gradebook.json");
    ASSERT_EQ(book["submissions"].size(), 3u) << book.dump(2);
    EXPECT_EQ((*row(book, "dora/lab-one.glsl"))["result"], "pass");
    EXPECT_EQ((*row(book, "01/gus.glsl"))["student"], "gus");
    EXPECT_EQ((*row(book, "01/gus.glsl"))["result"], "pass");
    const json& students = book["summary"]["students"];
    ASSERT_EQ(students.size(), 2u) << students.dump();  // dora and gus; the folder 01 is no student
    EXPECT_EQ(students[0]["student"], "dora");
    EXPECT_EQ(students[1]["student"], "gus");
    const json& slow = *row(book, "dora/slow.glsl");
    EXPECT_EQ(slow["result"], "fail");
    EXPECT_EQ(slow["failing"], "time limit");
    EXPECT_TRUE(contains(slow["first_hint"].get<std::string>(), "did not finish within 15 s")) << slow.dump(2);
    // The manifest itself is a row too: every entry of the class is listed.
    ASSERT_EQ(book["skipped"].size(), 2u) << book["skipped"].dump(2);
    EXPECT_TRUE(contains(book["skipped"][0]["reason"].get<std::string>(), "ignored by the grade manifest's files[0]"));
    EXPECT_EQ(book["skipped"][1]["file"], "grade.json");
    EXPECT_TRUE(contains(book["skipped"][1]["reason"].get<std::string>(), "the grade manifest of this run"));
    // The killed check's process group is gone, render process included.
    EXPECT_TRUE(processes_mentioning(dir.string()).empty());
    EXPECT_TRUE(temp_files(out).empty());
}

// Starts `whitted ARGS...` without waiting, its output to LOG and LOG.err.
pid_t start_whitted(std::vector<std::string> args, const std::string& log) {
    args.insert(args.begin(), WHITTED_BINARY);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, (log + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = -1;
    EXPECT_EQ(posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

pid_t parent_of(pid_t pid) {
    const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
    const auto close = stat.rfind(')');
    if (close == std::string::npos) return -1;
    std::istringstream rest(stat.substr(close + 2));
    std::string state;
    long ppid = -1;
    rest >> state >> ppid;
    return static_cast<pid_t>(ppid);
}

TEST(Grade, ACheckThatDiesIsAFailWithTheSignalAndItsChildrenEnd) {
    TempDir tmp;
    const fs::path dir = tmp / "class", out = tmp / "book";
    write(dir / "eve" / "8.glsl", endless_loop());
    const pid_t grade = start_whitted({"grade", dir.string(), "--out", out.string(), "--timeout", "60"}, (tmp / "log").string());
    // The check is the child of grade; its render process, the check's child.
    pid_t check = -1;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < until) {
        int children = 0;
        for (pid_t p : processes_mentioning(dir.string() + "/eve"))
            if (parent_of(p) == grade) check = p;
            else ++children;
        if (check > 0 && children > 0) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_GT(check, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(kill(check, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(grade, &status, 0), grade);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << read_file(tmp / "log.err");
    const json book = read_json(out / "gradebook.json");
    const json& eve = *row(book, "eve/8.glsl");
    EXPECT_EQ(eve["result"], "fail");
    EXPECT_EQ(eve["failing"], "crash");
    EXPECT_TRUE(contains(eve["first_hint"].get<std::string>(), "the check died of signal 9 (Killed)")) << eve.dump(2);
    // The orphaned render process was ended with the check's group.
    EXPECT_TRUE(processes_mentioning(dir.string()).empty());
}

TEST(Grade, AChecksEnvironmentErrorIsNotTheStudentsFail) {
    TempDir tmp;
    const fs::path dir = tmp / "class", out = tmp / "book";
    write(dir / "fay" / "ex2.glsl", stub("02-phong"));
    // Each check finds no shader directory: status 3, the machine's fault.
    const Result r = whitted::test::run_with("WHITTED_SHADER_DIR=" + (tmp / "none").string(),
                                             {"grade", dir.string(), "--out", out.string(), "--exercises", (kExercises / "exercises.json").string()});
    EXPECT_EQ(r.status, 3) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "no submission could be checked")) << r.err;
    const json book = read_json(out / "gradebook.json");
    const json& fay = *row(book, "fay/ex2.glsl");
    EXPECT_EQ(fay["result"], "error");
    EXPECT_EQ(fay["failing"], "environment");
    EXPECT_TRUE(contains(fay["first_hint"].get<std::string>(), "WHITTED_SHADER_DIR")) << fay.dump(2);
    EXPECT_EQ(book["summary"]["students"][0]["errors"], 1);
    EXPECT_EQ(book["summary"]["students"][0]["failed"], 0);
    // An error has no score: it says nothing of the student.
    EXPECT_TRUE(std::regex_search(read_file(out / "gradebook.csv"), std::regex("\nfay,02-phong,error,,,[0-9]+,environment,")))
        << read_file(out / "gradebook.csv");
    EXPECT_TRUE(book["submissions"][0]["score"].is_null());
}

TEST(Grade, SigintKillsTheChecksAndLeavesNoTemporaryFiles) {
    TempDir tmp;
    const fs::path dir = tmp / "class", out = tmp / "book";
    for (const char* s : {"a", "b", "c"}) write(dir / s / "08-antialiasing.glsl", endless_loop());
    // Anything the checks made in $TMPDIR would be in this run's own (their
    // render processes send their images through a pipe and make none).
    const fs::path scratch = tmp / "scratch";
    fs::create_directories(scratch);
    ASSERT_EQ(setenv("TMPDIR", scratch.c_str(), 1), 0);
    const pid_t grade = start_whitted({"grade", dir.string(), "--out", out.string(), "--jobs", "2", "--timeout", "60"}, (tmp / "log").string());
    unsetenv("TMPDIR");
    ASSERT_GT(grade, 0);

    // Wait until both checks run (and their render processes), then ^C.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (processes_mentioning(dir.string()).size() < 5 && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_GE(processes_mentioning(dir.string()).size(), 5u) << "grade, two checks and their render processes";
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_TRUE(fs::is_empty(scratch)) << "a running check made " << fs::directory_iterator(scratch)->path();
    ASSERT_EQ(kill(grade, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(waitpid(grade, &status, 0), grade);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;

    // The checks end by their own cleanup, within moments.
    const auto gone = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!processes_mentioning(dir.string()).empty() && std::chrono::steady_clock::now() < gone)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_TRUE(processes_mentioning(dir.string()).empty());
    EXPECT_TRUE(temp_files(out).empty());
    EXPECT_FALSE(fs::exists(out / "gradebook.csv"));
    EXPECT_FALSE(fs::exists(out / "gradebook.json"));
    // Nothing of the checks' is left in $TMPDIR.
    EXPECT_TRUE(fs::is_empty(scratch)) << fs::directory_iterator(scratch)->path();
}

TEST(Grade, BadInputIsNamedAndNothingIsWritten) {
    TempDir tmp;
    const fs::path out = tmp / "book";
    Result r = whitted({"grade", (tmp / "nope").string(), "--out", out.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "nope: no such directory")) << r.err;

    write(tmp / "class" / "ann" / "notes.glsl", "void main() {}\n");
    r = whitted({"grade", (tmp / "class").string(), "--out", out.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "no submission to check")) << r.err;
    EXPECT_TRUE(contains(r.err, "ann/notes.glsl: its name says no exercise")) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "not even the output directory";

    write(tmp / "class" / "grade.json", R"({ "files": [ { "glob": "*", "exercise": 12 } ] })");
    r = whitted({"grade", (tmp / "class").string(), "--out", out.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "grade.json:1:41: files[0].exercise: no exercise \"12\"")) << r.err;
    write(tmp / "class" / "grade.json", R"({ "files": [ { "glob": "*", "exercise": 2, "student": "name" } ] })");
    r = whitted({"grade", (tmp / "class").string(), "--out", out.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "grade.json:1:55: files[0].student: must be \"folder\"")) << r.err;

    r = whitted({"grade", (tmp / "class").string(), "--jobs", "0"});
    EXPECT_EQ(r.status, 2) << r.err;
    fs::remove(tmp / "class" / "grade.json");
    r = whitted({"grade", (tmp / "class").string(), "--out", (tmp / "class").string()});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "is inside the submissions folder")) << r.err;
    // Inside it, or above it: students control every name there.
    r = whitted({"grade", (tmp / "class").string(), "--out", (tmp / "class" / "ann" / "book").string()});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "is inside the submissions folder")) << r.err;
    EXPECT_FALSE(fs::exists(tmp / "class" / "ann" / "book"));
    r = whitted({"grade", (tmp / "class").string(), "--out", tmp.path().string()});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "holds the submissions folder")) << r.err;
}

// ---- check --json, what grade reads ----

TEST(CheckJson, ExitStatusesAreZeroPassOneFailTwoUsageThreeEnvironment) {
    TempDir tmp;
    write(tmp / "mine" / "02-phong.glsl", right("02-phong"));
    Result r = whitted({"check", "2", (tmp / "mine" / "02-phong.glsl").string(), "--json", "--out", (tmp / "out").string()});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    json report = json::parse(r.out);
    EXPECT_TRUE(report["pass"].get<bool>());
    EXPECT_EQ(report["failing"], "");
    for (const char* key : {"exercise", "name", "file", "pass", "problem", "failing", "first_hint", "views"})
        EXPECT_TRUE(report.contains(key)) << key;

    r = whitted({"check", "2", (kExercises / "02-phong.glsl").string(), "--json", "--out", (tmp / "out").string()});
    ASSERT_EQ(r.status, 1) << r.out << r.err;
    report = json::parse(r.out);
    EXPECT_FALSE(report["pass"].get<bool>());
    EXPECT_FALSE(report["failing"].get<std::string>().empty());
    EXPECT_FALSE(report["first_hint"].get<std::string>().empty());

    r = whitted({"check", "2", "--json"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.out.empty());

    r = whitted::test::run_with("WHITTED_SHADER_DIR=" + (tmp / "none").string(),
                                {"check", "2", (kExercises / "02-phong.glsl").string(), "--json", "--exercises",
                                 (kExercises / "exercises.json").string(), "--out", (tmp / "out").string()});
    EXPECT_EQ(r.status, 3) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "WHITTED_SHADER_DIR")) << r.err;
    // One JSON object on stdout for every status but 2: the machine's fault, said so.
    report = json::parse(r.out);
    EXPECT_FALSE(report["pass"].get<bool>());
    EXPECT_EQ(report["status"], 3);
    EXPECT_EQ(report["failing"], "environment");
    EXPECT_TRUE(contains(report["first_hint"].get<std::string>(), "WHITTED_SHADER_DIR")) << r.out;

    // A file refused before any report (1): the object says why.
    r = whitted({"check", "2", (tmp / "none.glsl").string(), "--json", "--out", (tmp / "out").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    report = json::parse(r.out);
    EXPECT_EQ(report["status"], 1);
    EXPECT_EQ(report["failing"], "input");
    EXPECT_TRUE(contains(report["first_hint"].get<std::string>(), "no such shader file")) << r.out;
}

// ---- a student's copy ----

TEST(ExerciseCopy, CopiesTheFileSaysHowToViewAndCheckAndNeverReplaces) {
    TempDir tmp;
    const fs::path dir = tmp / "mine";
    Result r = whitted({"exercise", "3", dir.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path copy = dir / "03-shadows.glsl";
    EXPECT_EQ(read_file(copy), stub("03-shadows"));
    // Not on the PATH here: the commands name the running executable.
    EXPECT_TRUE(contains(r.out, shown(WHITTED_BINARY) + " view ")) << r.out;
    // The file's header's --depth 0, in every scene of the exercise.
    EXPECT_TRUE(contains(r.out, "scenes/exercises/shadows.json --shader " + shown(copy) + " --depth 0\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "scenes/exercises/phong.json --shader " + shown(copy) + " --depth 0\n")) << r.out;
    // Normalised: the manifest's "../../scenes" never shows. (The copy itself may lie
    // above the current directory: a clone in /tmp sees its temporary folder as "../".)
    EXPECT_FALSE(contains(r.out, "/../") || contains(r.out, "../scenes")) << "paths relative to the current directory, normalised: " << r.out;
    EXPECT_TRUE(contains(r.out, shown(WHITTED_BINARY) + " check 3 " + shown(copy))) << r.out;

    // A second copy would replace the student's work: refused, file untouched.
    write(copy, "// my work\n");
    r = whitted({"exercise", "shadows", dir.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "03-shadows.glsl: already exists; whitted exercise never replaces a file")) << r.err;
    EXPECT_EQ(read_file(copy), "// my work\n");
    EXPECT_TRUE(temp_files(dir).empty());

    r = whitted({"exercise", "12", dir.string()});
    EXPECT_EQ(r.status, 2) << r.err;
}

// Issue 24: the printed commands run as printed, from where exercise ran:
// the check line checks the copy; with whitted on the PATH they say whitted.
TEST(ExerciseCopy, ThePrintedCommandsRunAsPrinted) {
    TempDir tmp;
    const std::string in_tmp = "cd " + whitted::test::quote(tmp.path().string()) + " && ";
    Result r = whitted::test::run_shell(in_tmp + "PATH=/usr/bin:/bin " + whitted::test::quote(WHITTED_BINARY) + " exercise 5 mine");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto at = r.out.find("check it:\n  ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string check = r.out.substr(at + 12, r.out.find('\n', at + 12) - at - 12);
    // Each path relative to that directory when it lies inside it, else absolute.
    const auto from_tmp = [&](const fs::path& p) {
        const fs::path a = fs::weakly_canonical(p), rel = a.lexically_relative(fs::weakly_canonical(tmp.path()));
        return !rel.empty() && *rel.begin() != ".." ? rel.string() : a.string();
    };
    EXPECT_EQ(check, from_tmp(WHITTED_BINARY) + " check 5 mine/05-reflection.glsl");
    EXPECT_TRUE(contains(r.out, from_tmp(WHITTED_BINARY) + " view " + from_tmp(fs::path(WHITTED_SOURCE_DIR) / "scenes/exercises/mirrors.json") +
                                    " --shader mine/05-reflection.glsl --depth 1\n"))
        << r.out;
    const Result checked = whitted::test::run_shell(in_tmp + check + " --out out");
    EXPECT_EQ(checked.status, 1) << checked.out << checked.err;  // the stub fails, and says where
    EXPECT_TRUE(contains(checked.out, "exercise 5")) << checked.out;
    EXPECT_TRUE(fs::exists(tmp / "out" / "report.txt"));

    const std::string bin = fs::path(WHITTED_BINARY).parent_path().string();
    r = whitted::test::run_shell(in_tmp + "PATH=" + whitted::test::quote(bin) + ":/usr/bin:/bin whitted exercise 5 theirs");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "\n  whitted check 5 theirs/05-reflection.glsl\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "\n  whitted view ")) << r.out;
}

TEST(ExerciseCopy, TheCopyFindsTheLibraryAndPassesARightSolution) {
    TempDir tmp;
    const fs::path dir = tmp / "mine";
    ASSERT_EQ(whitted({"exercise", "1", dir.string()}).status, 0);
    const fs::path copy = dir / "01-ray-casting.glsl";
    // The stub as copied compiles there and fails; the solution there passes.
    Result r = whitted({"check", "1", copy.string(), "--out", (tmp / "out").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_FALSE(contains(r.out, "does not compile")) << r.out;
    write(copy, right("01-ray-casting"));
    r = whitted({"check", "1", copy.string(), "--out", (tmp / "out").string()});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    // The reference solution there (the tracer's own stages) is not the student's work.
    write(copy, solution("01-ray-casting"));
    r = whitted({"check", "1", copy.string(), "--out", (tmp / "out").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "the line `#define WHITTED_OWN_CAMERA` of the exercise's file is missing")) << r.out;
}

}  // namespace
