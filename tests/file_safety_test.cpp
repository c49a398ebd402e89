// The files a command reads and writes (issue 13): inputs are checked before
// use and never block, outputs appear whole or not at all and never replace
// an input, a signal leaves no temporary file, JSON is parsed strictly, and
// text from the input is made safe to print.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/output_file.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "core/scene_loader.hpp"
#include "core/signal_cleanup.hpp"
#include "temp_dir.hpp"

namespace whitted {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

// ------------------------------------------------------------ inputs

TEST(InputFile, ReadsARegularFileWhole) {
    Inputs inputs;
    TempDir dir;
    write(dir / "a.json", std::string(100000, 'x'));
    EXPECT_EQ(inputs.read(dir / "a.json", "scene file", kMaxSceneBytes).size(), 100000u);
}

TEST(InputFile, ANamedPipeIsRefusedWithoutBlocking) {
    Inputs inputs;
    TempDir dir;
    ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
    // No writer ever opens it: a blocking open would hang the test (CTest's timeout fails it).
    const std::string e = error_of([&] { inputs.read(dir / "pipe", "scene file", kMaxSceneBytes); });
    EXPECT_NE(e.find("named pipe"), std::string::npos) << e;
    EXPECT_NE(e.find((dir / "pipe").string()), std::string::npos) << e;
}

TEST(InputFile, DevicesDirectoriesAndMissingFilesAreNamedAsSuch) {
    Inputs inputs;
    TempDir dir;
    EXPECT_NE(error_of([&] { inputs.read("/dev/zero", "scene file", kMaxSceneBytes); }).find("character device"), std::string::npos);
    EXPECT_NE(error_of([&] { inputs.read(dir.path(), "scene file", kMaxSceneBytes); }).find("is a directory"), std::string::npos);
    EXPECT_NE(error_of([&] { inputs.read(dir / "none.json", "scene file", kMaxSceneBytes); }).find("no such scene file"),
              std::string::npos);
    const std::string in_missing_dir = error_of([&] { inputs.read(dir / "nodir" / "a.json", "shader", kMaxTextBytes); });
    EXPECT_NE(in_missing_dir.find("the directory " + (dir / "nodir").string() + " does not exist"), std::string::npos) << in_missing_dir;
    write(dir / "f", "x");
    EXPECT_NE(error_of([&] { inputs.read(dir / "f" / "a.json", "shader", kMaxTextBytes); }).find("is a file, not a directory"),
              std::string::npos);
    EXPECT_NE(error_of([&] { inputs.check("/dev/null", "image", kMaxImageBytes); }).find("character device"), std::string::npos);
}

TEST(InputFile, TheSizeLimitIsCheckedBeforeReading) {
    Inputs inputs;
    TempDir dir;
    write(dir / "big.json", std::string(2000, ' '));
    const std::string e = error_of([&] { inputs.read(dir / "big.json", "scene file", 1000); });
    EXPECT_NE(e.find("is 2000 bytes; a scene file may be at most 1000 bytes"), std::string::npos) << e;
    EXPECT_EQ(inputs.read(dir / "big.json", "scene file", 2000).size(), 2000u);
}

TEST(InputFile, EveryAliasOfAnInputIsAnInput) {
    Inputs inputs;
    TempDir dir;
    write(dir / "s.json", "{}");
    write(dir / "other.json", "{}");
    fs::create_hard_link(dir / "s.json", dir / "hard.json");
    fs::create_symlink("s.json", dir / "sym.png");
    EXPECT_FALSE(inputs.contains(dir / "s.json"));
    inputs.read(dir / "s.json", "scene file", kMaxSceneBytes);
    EXPECT_TRUE(inputs.contains(dir / "s.json"));
    EXPECT_TRUE(inputs.contains(dir / "hard.json"));
    EXPECT_TRUE(inputs.contains(dir / "sym.png"));
    EXPECT_TRUE(inputs.contains(dir.path() / "." / ".." / dir.path().filename() / "s.json"));
    EXPECT_FALSE(inputs.contains(dir / "other.json"));
    EXPECT_NE(inputs.description(dir / "hard.json").find("the scene file"), std::string::npos);
}

// The parts of the error `f` throws (its text is exactly their description).
ErrorDetail error_detail(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        EXPECT_EQ(e.what(), describe(e.detail()));
        return e.detail();
    }
    ADD_FAILURE() << "no error";
    return {};
}

TEST(InputFile, ErrorsCarryTheFileAsAField) {
    TempDir dir;
    Inputs inputs;
    ErrorDetail d = error_detail([&] { inputs.read(dir / "none.json", "scene file", kMaxSceneBytes); });
    EXPECT_EQ(d.subject, (dir / "none.json").string());
    EXPECT_EQ(d.reason, "no such scene file (check the path)");
    write(dir / "s.json", "{}");
    inputs.read(dir / "s.json", "scene file", kMaxSceneBytes);
    d = error_detail([&] { OutputFile out(dir / "s.json", inputs, "image"); });
    EXPECT_EQ(d.subject, (dir / "s.json").string());
    EXPECT_EQ(d.reason, "is the scene file " + (dir / "s.json").string() + ", an input of this command; write the image to another file");
    EXPECT_EQ(d.fix, "nothing was written");
    d = error_detail([&] { ensure_output_directory(dir / "s.json", "--out"); });
    EXPECT_EQ(d.subject, "--out " + (dir / "s.json").string());
    EXPECT_EQ(d.reason, "is a file, not a directory");
    EXPECT_EQ(d.fix, "give a directory (created if missing)");
}

TEST(InputFile, APathIsPrintedOneWayFromAnyWorkingDirectory) {
    // Relative paths as given, absolute ones shortened only inside the
    // working directory: a message never gains a "../" its user did not type.
    TempDir dir;
    const std::filesystem::path before = std::filesystem::current_path();
    std::filesystem::create_directories(dir / "run");
    std::filesystem::current_path(dir / "run");
    const std::string inside = display_path(dir / "run" / "a" / ".." / "b.json");
    const std::string outside = display_path(dir / "c.json");
    const std::string as_given = display_path("../x/./c.json");
    const std::string escaped = display_path(dir / "run" / "new\nline");
    std::filesystem::current_path(before);
    EXPECT_EQ(inside, "b.json");
    EXPECT_EQ(outside, (dir / "c.json").string());
    EXPECT_EQ(as_given, "../x/c.json");
    EXPECT_EQ(escaped, printable("new\nline"));
}

// The code and the parts of the error `f` throws.
std::pair<ExitCode, ErrorDetail> error_parts(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        EXPECT_EQ(e.what(), describe(e.detail()));
        return {e.code(), e.detail()};
    }
    ADD_FAILURE() << "no error";
    return {ExitCode::Ok, {}};
}

TEST(Errors, ASceneValueOutOfRangeCarriesItsFileKeyPathAndPosition) {
    TempDir dir;
    const std::string camera = "\"camera\": {\"position\": [0, 0, 5], \"look_at\": [0, 0, 0], \"vfov\": 40}";
    write(dir / "s.json", "{\n  " + camera + ",\n  \"image\": {\"width\": 0}\n}\n");
    auto [code, d] = error_parts([&] { Inputs inputs; load_scene(dir / "s.json", inputs); });
    EXPECT_EQ(code, ExitCode::InvalidInput);
    EXPECT_EQ(d.subject, (dir / "s.json").string());
    EXPECT_EQ(d.line, 3u);
    EXPECT_EQ(d.column, 22u);
    EXPECT_EQ(d.key, "image.width");
    EXPECT_EQ(d.reason, "must be " + kImageSide.between() + " pixels");
    EXPECT_EQ(d.fix, "");
    // An error of the panorama's own file becomes the reason at the scene's key.
    write(dir / "p.json", "{" + camera + ", \"panorama\": \"missing.exr\"}");
    std::tie(code, d) = error_parts([&] { Inputs inputs; load_scene(dir / "p.json", inputs); });
    EXPECT_EQ(code, ExitCode::InvalidInput);
    EXPECT_EQ(d.subject, (dir / "p.json").string());
    EXPECT_EQ(d.key, "panorama");
    EXPECT_EQ(d.reason, "the panorama file " + (dir / "missing.exr").string() + " does not exist (paths are relative to the scene file)");
}

TEST(Errors, UsageAndEnvironmentErrorsCarryTheOptionOrTheResource) {
    TempDir dir;
    Inputs inputs;
    auto [code, d] = error_parts([&] { check_output_path(dir / "a.jpg", inputs, "--output"); });
    EXPECT_EQ(code, ExitCode::Usage);
    EXPECT_EQ(d.subject, "--output");
    EXPECT_EQ(d.key, (dir / "a.jpg").string());
    EXPECT_EQ(d.reason, "use a .png (8-bit) or .exr (float) file name");
    std::tie(code, d) = error_parts([&] { ensure_output_directory("", "--out"); });
    EXPECT_EQ(code, ExitCode::Usage);
    EXPECT_EQ(d.subject, "--out");
    EXPECT_EQ(d.reason, "the directory name is empty");
    // /proc takes no new folder, not even from root.
    std::tie(code, d) = error_parts([&] { ensure_output_directory("/proc/whitted-test/out", "--out"); });
    EXPECT_EQ(code, ExitCode::Environment);
    EXPECT_EQ(d.subject, "--out /proc/whitted-test/out");
    EXPECT_EQ(d.reason.rfind("cannot create the directory: ", 0), 0u) << d.reason;
    EXPECT_EQ(d.fix, "");
}

TEST(InputFile, EachCommandHasItsOwnInputs) {
    // Two commands in one process (a test binary, the server) never see
    // each other's reads: what one read, the other may write.
    TempDir dir;
    write(dir / "s.json", "{}");
    Inputs first, second;
    first.read(dir / "s.json", "scene file", kMaxSceneBytes);
    EXPECT_TRUE(first.contains(dir / "s.json"));
    EXPECT_FALSE(second.contains(dir / "s.json"));
    EXPECT_NE(error_of([&] { OutputFile out(dir / "s.json", first, "image"); }).find("an input of this command"), std::string::npos);
    OutputFile out(dir / "s.json", second, "image");
    out.write("image");
    out.commit();
    EXPECT_EQ(slurp(dir / "s.json"), "image");
}

// ------------------------------------------------------------ outputs

TEST(OutputFile, AppearsOnlyWhenCommitted) {
    Inputs inputs;
    TempDir dir;
    {
        OutputFile out(dir / "a.csv", inputs, "table");
        out.write("1,2\n");
        // Meanwhile only a hidden temporary file is there, with the extension.
        const auto during = names(dir.path());
        ASSERT_EQ(during.size(), 1u);
        EXPECT_EQ(during[0].rfind(".a.tmp-", 0), 0u) << during[0];
        EXPECT_EQ(fs::path(during[0]).extension(), ".csv");
        out.commit();
    }
    EXPECT_EQ(names(dir.path()), std::vector<std::string>{"a.csv"});
    EXPECT_EQ(slurp(dir / "a.csv"), "1,2\n");
    {
        OutputFile out(dir / "a.csv", inputs, "table");
        out.write("half");
    }  // not committed: the old file stays, the temporary one goes
    EXPECT_EQ(names(dir.path()), std::vector<std::string>{"a.csv"});
    EXPECT_EQ(slurp(dir / "a.csv"), "1,2\n");
}

TEST(OutputFile, NeverReplacesAnInput) {
    Inputs inputs;
    TempDir dir;
    write(dir / "s.json", "scene");
    inputs.read(dir / "s.json", "scene file", kMaxSceneBytes);
    fs::create_hard_link(dir / "s.json", dir / "hard.png");
    fs::create_symlink("s.json", dir / "link.png");
    for (const fs::path& target : {dir / "s.json", dir / "hard.png", dir / "link.png", dir.path() / "." / "s.json"}) {
        const std::string e = error_of([&] { OutputFile out(target, inputs, "image"); });
        EXPECT_NE(e.find("an input of this command"), std::string::npos) << target << ": " << e;
        EXPECT_NE(e.find("nothing was written"), std::string::npos) << e;
    }
    EXPECT_EQ(slurp(dir / "s.json"), "scene");
    EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
    EXPECT_EQ(names(dir.path()), (std::vector<std::string>{"hard.png", "link.png", "s.json"}));
}

TEST(OutputFile, AnInputReadAfterTheReservationIsCaughtAtCommit) {
    Inputs inputs;
    TempDir dir;
    write(dir / "late.glsl", "shader");
    OutputFile out(dir / "late.glsl", inputs, "image");
    out.write("image bytes");
    inputs.read(dir / "late.glsl", "shader", kMaxTextBytes);
    EXPECT_THROW(out.commit(), InputError);
    EXPECT_EQ(slurp(dir / "late.glsl"), "shader");
    EXPECT_EQ(names(dir.path()), std::vector<std::string>{"late.glsl"});
}

TEST(OutputFile, WritesThroughASymlinkAndKeepsIt) {
    Inputs inputs;
    TempDir dir;
    fs::create_directories(dir / "real");
    write(dir / "real" / "x.png", "old");
    fs::create_symlink("real/x.png", dir / "link.png");
    fs::create_symlink("real/new.png", dir / "dangling.png");
    {
        OutputFile out(dir / "link.png", inputs, "image");
        EXPECT_EQ(out.final_path(), dir / "real" / "x.png");
        out.write("new");
        out.commit();
    }
    EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
    EXPECT_EQ(slurp(dir / "real" / "x.png"), "new");
    {
        OutputFile out(dir / "dangling.png", inputs, "image");
        out.write("created");
        out.commit();
    }
    EXPECT_TRUE(fs::is_symlink(dir / "dangling.png"));
    EXPECT_EQ(slurp(dir / "real" / "new.png"), "created");
}

TEST(OutputFile, RefusesDirectoriesDevicesAndMissingDirectories) {
    Inputs inputs;
    TempDir dir;
    fs::create_directories(dir / "sub");
    EXPECT_NE(error_of([&] { OutputFile out(dir / "sub", inputs, "image"); }).find("is a directory"), std::string::npos);
    EXPECT_NE(error_of([&] { OutputFile out("/dev/null", inputs, "image"); }).find("not a regular file"), std::string::npos);
    EXPECT_NE(error_of([&] { OutputFile out(dir / "nodir" / "x.png", inputs, "image"); }).find("does not exist (create it first)"),
              std::string::npos);
    write(dir / "file", "x");
    EXPECT_NE(error_of([&] { OutputFile out(dir / "file" / "x.png", inputs, "image"); }).find("is a file, not a directory"),
              std::string::npos);
    EXPECT_NE(error_of([&] { ensure_output_directory(dir / "file", "--images"); }).find("--images " + (dir / "file").string() + ": is a file"),
              std::string::npos);
    EXPECT_EQ(names(dir.path()), (std::vector<std::string>{"file", "sub"}));
}

TEST(OutputFile, KeepsTheModeOfTheFileItReplaces) {
    Inputs inputs;
    TempDir dir;
    write(dir / "x.txt", "old");
    ::chmod((dir / "x.txt").c_str(), 0640);
    write_text_file(dir / "x.txt", "new", "table", inputs);
    struct stat st {};
    ASSERT_EQ(::stat((dir / "x.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(slurp(dir / "x.txt"), "new");
}

// A signal ends the process by that signal and takes the temporary file with it.
TEST(SignalCleanup, SigintSigtermAndSighupRemoveTheTemporaryFile) {
    Inputs inputs;
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        TempDir dir;
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            install_signal_cleanup();
            OutputFile out(dir / "x.png", inputs, "image");
            out.write("partial");
            ::kill(::getpid(), sig);
            _exit(0);  // not reached
        }
        int status = 0;
        ASSERT_EQ(waitpid(pid, &status, 0), pid);
        EXPECT_TRUE(WIFSIGNALED(status)) << "signal " << sig;
        if (WIFSIGNALED(status)) {
            EXPECT_EQ(WTERMSIG(status), sig);
        }
        EXPECT_TRUE(names(dir.path()).empty()) << "signal " << sig << " left " << names(dir.path()).size() << " files";
    }
}

// ------------------------------------------------------------ JSON

// The parts of the InputError that reading `text` as "f.json" throws.
ErrorDetail json_error(const std::string& text, const std::function<void(const JsonValue&)>& read = {}) {
    try {
        const JsonFile file(text, "f.json");
        if (read) read(file.root());
    } catch (const InputError& e) {
        EXPECT_EQ(e.what(), describe(e.detail()));
        return e.detail();
    }
    ADD_FAILURE() << "accepted: " << text;
    return {};
}

// file, line, column, key path, reason (a prefix of it), fix
void expect_detail(const ErrorDetail& d, std::size_t line, std::size_t column, const std::string& key, const std::string& reason,
                   const std::string& fix = {}) {
    EXPECT_EQ(d.subject, "f.json");
    EXPECT_EQ(d.line, line) << d.reason;
    EXPECT_EQ(d.column, column) << d.reason;
    EXPECT_EQ(d.key, key);
    EXPECT_EQ(d.reason.substr(0, reason.size()), reason) << d.reason;
    EXPECT_EQ(d.fix, fix);
}

TEST(JsonFile, StrictWhereNlohmannIsNot) {
    expect_detail(json_error(std::string("{\"a\": 1}\n\0garbage", 17)), 2, 1, "", "holds a NUL byte (offset 9)",
                  "JSON is UTF-8 text (is it the right file?)");
    expect_detail(json_error("{\"a\": 1} x"), 1, 10, "", "malformed JSON: syntax error");
    expect_detail(json_error("{\"a\": [1, 1e-400]}"), 1, 11, "a[1]", "is too small to represent (1e-400 underflows to 0)",
                  "write 0 if 0 is meant");
    expect_detail(json_error("{\"a\": {\"b\": 1e999}}"), 1, 13, "a.b", "must be finite");
    expect_detail(json_error("{\"a\": {\n  \"b\": 1,\n  \"b\": 2}}"), 3, 3, "a.b", "duplicate key");
    EXPECT_EQ(json_error(std::string(100000, '[')).reason.rfind("nested deeper than 32 levels", 0), 0u);
    expect_detail(json_error("{\"panorama\": \"sky.exr\\u0000junk\"}"), 1, 14, "panorama", "holds a NUL character", "remove it");
    EXPECT_EQ(JsonFile(std::string("// comment\n{\"a\": [0, 0.0, 1e-300, -0e5]} // end\n"), "f.json").json()["a"].size(), 4u);
}

TEST(JsonFile, KeysAreEscapedInMessages) {
    const ErrorDetail e = json_error("{\"\\u001b[31mred\": {\"k\": 1, \"k\": 2}}");
    EXPECT_EQ(e.key, "\\e[31mred.k");
    EXPECT_EQ(e.reason, "duplicate key (each key may appear once)");
}

// Each error of a read is placed at the value it is about, past comments,
// a byte-order mark and numbers that end the text.
TEST(JsonFile, ReadsNameTheKeyPathAndThePosition) {
    const std::string text = "\xEF\xBB\xBF// c\n{ \"n\": 7, /* c */ \"list\": [1,\n  \"two\"],\n  \"o\": {\"colour\": 3}, \"x\": 1.5}";
    expect_detail(json_error(text, [](const JsonValue& r) { r.at("list").items()[1].number(); }), 3, 3, "list[1]",
                  "must be a number, not a string");
    expect_detail(json_error(text, [](const JsonValue& r) { r.at("n").integer(0, 5); }), 2, 8, "n", "must be between 0 and 5");
    expect_detail(json_error(text, [](const JsonValue& r) { r.at("x").integer(); }), 4, 28, "x", "must be an integer, not a fraction");
    expect_detail(json_error(text, [](const JsonValue& r) { r.at("o").object({"color"}); }), 4, 9, "o.colour",
                  "unknown key (did you mean \"color\"?)", "allowed here: color");
    expect_detail(json_error(text, [](const JsonValue& r) { r.at("o").at("size"); }), 4, 8, "o.size", "missing required key");
    expect_detail(json_error(text, [](const JsonValue& r) { r.at("list").object(); }), 2, 27, "list", "must be an object, not an array");
    expect_detail(json_error("[1, 2]", [](const JsonValue& r) { r.object(); }), 1, 1, "(top level)", "must be an object");
    expect_detail(json_error("{\"a\": 12}", [](const JsonValue& r) { r.at("a").string(); }), 1, 7, "a", "must be a string, not a number");
    EXPECT_EQ(describe(json_error("{\"a\":\n 12}", [](const JsonValue& r) { r.at("a").fail("is wrong", "write 13"); })),
              "f.json:2:2: a: is wrong; write 13");
}

TEST(Printable, EscapesEveryControlCharacter) {
    EXPECT_EQ(printable("a\x1b[31mb\tc\nd\x7f\x01"), "a\\e[31mb\\tc\\nd\\x7f\\x01");
    EXPECT_EQ(printable("line\nnext", true), "line\nnext");
    EXPECT_EQ(printable("\xc2\x9b" "31m caf\xc3\xa9"), "\\u009b31m caf\xc3\xa9");  // C1 CSI escaped, é kept
}

}  // namespace
}  // namespace whitted
