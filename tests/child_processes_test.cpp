// The one supervisor of child processes (core/child_processes.hpp): programs
// and forks alike get a time limit, a kill, their own group and one mapping
// of how they ended; and a check's result is read from its own descriptor
// into a typed value (classroom/check_process.hpp), never from its stdout.
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "classroom/check_process.hpp"
#include "core/child_processes.hpp"
#include "core/output_file.hpp"

namespace whitted {
namespace {

ChildOutcome run_one(const ChildCommand& c) {
    ChildOutcome got;
    int calls = 0;
    run_child_commands({c}, 1, [&](std::size_t, const ChildOutcome& o) {
        got = o;
        ++calls;
    });
    EXPECT_EQ(calls, 1);
    return got;
}

ChildCommand fork_running(std::function<int()> body) {
    ChildCommand c;
    c.run = std::move(body);
    c.limit_seconds = 20;
    return c;
}

TEST(Supervisor, AProgramsStatusAndOutputComeBack) {
    ChildCommand c;
    c.program = "/bin/sh";
    c.argv = {"sh", "-c", "echo out; echo err >&2; echo result >&4; exit 3"};
    c.result_fd = 4;
    const ChildOutcome o = run_one(c);
    EXPECT_EQ(o.end, ChildOutcome::End::Exited);
    EXPECT_EQ(o.exit_status, 3);
    EXPECT_EQ(o.out, "out\n");
    EXPECT_EQ(o.err, "err\n");
    EXPECT_EQ(o.result, "result\n");
    EXPECT_EQ(how_it_ended(o, 20), "ended with status 3");
}

// fd3 and the result pipe never overwrite each other, whatever numbers
// they had here: the descriptor passed as fd 3 is this process's fd 9, the
// result descriptor 9 too.
TEST(Supervisor, TheDescriptorPassedAsThreeAndTheResultsAreKeptApart) {
    char name[] = "/tmp/whitted-supervisor-XXXXXX";
    const int file = ::mkstemp(name);
    ASSERT_GE(file, 0);
    ::unlink(name);
    for (const bool fork : {false, true}) {
        ASSERT_EQ(::ftruncate(file, 0), 0);
        ASSERT_EQ(::lseek(file, 0, SEEK_SET), 0);
        ChildCommand c;
        if (fork) {
            c.run = [] { return write_all(3, "three\n") == 0 && write_all(9, "result\n") == 0 ? 0 : 1; };
        } else {
            c.program = "/bin/sh";
            c.argv = {"sh", "-c", "echo three >&3; echo result >&9"};
        }
        c.result_fd = 9;
        c.fd3 = [file] { return ::dup2(file, 9); };
        const ChildOutcome o = run_one(c);
        EXPECT_EQ(o.exit_status, 0) << fork << o.err;
        EXPECT_EQ(o.result, "result\n") << fork;
        char got[16] = {};
        EXPECT_EQ(::pread(file, got, sizeof got - 1, 0), 6) << fork;
        EXPECT_STREQ(got, "three\n") << fork;
    }
    ::close(file);
}

TEST(Supervisor, AForkRunsItsBodyAndWritesItsResultApartFromStdout) {
    ChildCommand c = fork_running([] {
        write_all(1, "printed\n");
        write_all(4, "{\"pass\":true}\n");
        return 1;
    });
    c.result_fd = 4;
    const ChildOutcome o = run_one(c);
    EXPECT_EQ(o.end, ChildOutcome::End::Exited);
    EXPECT_EQ(o.exit_status, 1);
    EXPECT_EQ(o.out, "printed\n");
    EXPECT_EQ(o.result, "{\"pass\":true}\n");
}

TEST(Supervisor, AForkThatCrashesIsSignalledAndNamed) {
    // SIGKILL: a sanitizer's handler would turn SIGSEGV into an exit.
    const ChildOutcome o = run_one(fork_running([] {
        ::kill(::getpid(), SIGKILL);
        return 0;
    }));
    EXPECT_EQ(o.end, ChildOutcome::End::Signalled);
    EXPECT_EQ(o.signal, SIGKILL);
    EXPECT_EQ(how_it_ended(o, 20), "died of signal 9 (Killed)");
}

TEST(Supervisor, AForkThatThrowsEndsWithStatus70) {
    const ChildOutcome o = run_one(fork_running([]() -> int { throw std::runtime_error("no"); }));
    EXPECT_EQ(o.end, ChildOutcome::End::Exited);
    EXPECT_EQ(o.exit_status, 70);
}

// SIGTERM at the limit is the signal's default in a fork (this process's
// clean-up handlers are not the child's); with no grace, SIGKILL at once.
TEST(Supervisor, OverItsLimitAForkIsStoppedWithOrWithoutGrace) {
    for (const double grace : {2.0, 0.0}) {
        ChildCommand c = fork_running([] {
            for (;;) ::pause();
            return 0;
        });
        c.limit_seconds = 0.3;
        c.grace_seconds = grace;
        const auto start = std::chrono::steady_clock::now();
        const ChildOutcome o = run_one(c);
        const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_EQ(o.end, ChildOutcome::End::TimedOut) << grace;
        EXPECT_LT(took, 5.0) << grace;
        EXPECT_EQ(how_it_ended(o, 0.3), "ran past its limit of 0.3 s and was stopped");
    }
}

TEST(Supervisor, AProgramThatCannotStartIsNamed) {
    ChildCommand c;
    c.program = "/nonexistent/whitted";
    c.argv = {"whitted"};
    const ChildOutcome o = run_one(c);
    EXPECT_EQ(o.end, ChildOutcome::End::NotStarted);
    EXPECT_NE(how_it_ended(o, 1).find("could not start: cannot start /nonexistent/whitted"), std::string::npos) << how_it_ended(o, 1);
}

ChildOutcome exited(int status, std::string result) {
    ChildOutcome o;
    o.end = ChildOutcome::End::Exited;
    o.exit_status = status;
    o.result = std::move(result);
    o.out = "{\"pass\":true}";  // stdout is never read for the result
    return o;
}

TEST(CheckResult, AReportIsReadIntoFields) {
    const auto r = classroom::check_result(exited(
        1, R"({"pass":false,"failing":"view low-light","first_hint":"too dark","warnings":["w"],)"
           R"("probes":[{"pass":true},{"pass":false}],"views":[{"pass":true}]})"));
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->refused_with);
    EXPECT_FALSE(r->pass);
    EXPECT_EQ(r->failing, "view low-light");
    EXPECT_EQ(r->first_hint, "too dark");
    EXPECT_EQ(r->parts_passed, 2);
    EXPECT_EQ(r->warnings, std::vector<std::string>{"w"});
}

TEST(CheckResult, ARefusalCarriesItsStatus) {
    const auto r = classroom::check_result(exited(3, R"({"pass":false,"status":3,"first_hint":"no GL"})"));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->refused_with, 3);
    EXPECT_EQ(r->first_hint, "no GL");
}

TEST(CheckResult, NoResultOrNotAReportIsNone) {
    for (const char* text : {"", "garbage", "[1]", "{\"pass\":1}", "{\"failing\":\"x\"}"})
        EXPECT_FALSE(classroom::check_result(exited(0, text))) << text;
    ChildOutcome crashed = exited(0, "{\"pass\":true}");
    crashed.end = ChildOutcome::End::Signalled;
    EXPECT_FALSE(classroom::check_result(crashed));
}

}  // namespace
}  // namespace whitted
