#include "server.hpp"

#include <httplib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fcntl.h>
#include <netdb.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "class_roster.hpp"
#include "slow_clients.hpp"
#include "classroom/check_process.hpp"
#include "classroom/exercise_check.hpp"
#include "classroom/gradebook.hpp"
#include "classroom/submissions.hpp"
#include "core/child_processes.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/output_tree.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"
#include "web_course.hpp"

namespace whitted::serve {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Limits of what a request may be (docs/cli.md, "whitted serve").
constexpr std::size_t kMaxBody = 256u << 10;     // a request's body
constexpr std::size_t kMaxSource = 128u << 10;   // a submitted shader
constexpr std::size_t kMaxJobsKept = 256;        // finished checks remembered (open mode: with their images)
constexpr std::size_t kHttpThreads = 48;         // threads kept for connections
constexpr std::size_t kMostHttpThreads = 512;    // the most, while every one is busy
constexpr time_t kReadTimeout = 5;               // seconds one read of a request may wait
constexpr std::chrono::seconds kRequestDeadline{15};  // a connection's time to a whole request, and between requests

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string read_whole(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return {};
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Each `from` that starts a path: not inside a longer name or path (a class
// folder "c" must leave "/proc/..." and "etc/x.glsl" as they are).
void replace_all(std::string& s, const std::string& from, const std::string& to) {
    if (from.empty()) return;
    const auto in_a_name = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/' || c == '~';
    };
    for (std::size_t at = s.find(from); at != std::string::npos;) {
        if (at > 0 && in_a_name(s[at - 1])) {
            at = s.find(from, at + 1);
            continue;
        }
        s.replace(at, from.size(), to);
        at = s.find(from, at + to.size());
    }
}

// Every string in `j` with the server's own paths replaced, so that a report
// shows the student nothing but their file's name and the library's names.
void scrub(json& j, const std::vector<std::pair<std::string, std::string>>& paths) {
    if (j.is_string()) {
        std::string s = j.get<std::string>();
        for (const auto& [from, to] : paths) replace_all(s, from, to);
        j = s;
    } else if (j.is_array() || j.is_object()) {
        for (auto& v : j) scrub(v, paths);
    }
}

struct Job {
    std::string id;     // 32 hex digits, the client's handle
    int student = -1;   // roster index; -1 in open mode
    std::string owner;  // who may read it: the student's id, or the client's address in open mode
    const classroom::Exercise* exercise = nullptr;
    fs::path file, include_root, out, work;  // the submission, its include root, the images' folder, open mode's temporary folder
    enum class State { Queued, Running, Done } state = State::Queued;
    Clock::time_point submitted;
    double queued_seconds = 0.0, check_seconds = 0.0;
    json report;  // the check's JSON report, scrubbed
    std::string verdict;
    std::map<std::string, std::string> images;  // "K/kind" -> PNG bytes (open mode)
};

class Server {
public:
    explicit Server(const ServeOptions& o) : opt_(o) {
        exercises_ = classroom::load_exercises(opt_.manifest.empty() ? classroom::default_manifest() : opt_.manifest, inputs_);
        course_ = build_web_course(exercises_, inputs_);
        for (const char* name : {"index.html", "app.js", "editor.js", "preview-worker.js", "app.css"}) {
            const fs::path p = opt_.web_dir / name;
            std::error_code ec;
            if (!fs::is_regular_file(p, ec))
                throw EnvironmentError({.subject = display_path(p), .reason = "the page is missing (build whitted with its page: cmake --build; or set "
                                        "WHITTED_WEB_DIR to the folder holding index.html, app.js, editor.js, preview-worker.js and app.css)"});
            pages_[name] = read_whole(p);
        }
        library_paths_ = {{shader_dir().string() + "/", ""}, {resolved(shader_dir()).string() + "/", ""},
                          {display_path(shader_dir()) + "/", ""}};
        limit_ = opt_.limit > 0.0 ? opt_.limit : 2.0 * opt_.timeout + 60.0;
        if (!opt_.class_dir.empty()) {
            open_class();
            // What was found, on disk at once: a kill between a verdict and
            // its gradebook left the file one verdict behind.
            write_gradebook();
        }
    }

    int run();

private:
    // --- the class ------------------------------------------------------
    void open_class() {
        roster_ = read_tokens(opt_.tokens, inputs_);
        class_tree_ = std::make_unique<OutputTree>(OutputTree::open(opt_.class_dir, "--class", inputs_));
        grade_tree_ = std::make_unique<OutputTree>(OutputTree::open(opt_.grade_dir, "--class (its grade folder)", inputs_));
        students_tree_ = std::make_unique<OutputTree>(grade_tree_->folder("students"));
        // What a restart finds: each stored submission's last verdict, or
        // (stopped before its check ended) a check to make again.
        for (std::size_t s = 0; s < roster_.students.size(); ++s)
            for (const auto& e : exercises_) {
                const fs::path file = submission_path(static_cast<int>(s), e);
                std::error_code ec;
                if (!fs::is_regular_file(fs::symlink_status(file, ec))) continue;
                const fs::path outcome = opt_.grade_dir / "students" / roster_.students[s].id / e.id() / "outcome.json";
                json j;
                try {
                    j = json::parse(read_whole(outcome));
                } catch (const json::exception&) {
                    j = nullptr;
                }
                if (j.is_object() && j.contains("exit_status")) {
                    latest_[{static_cast<int>(s), e.number}] = outcome_from_json(j);
                } else {
                    auto job = make_job(static_cast<int>(s), roster_.students[s].id, e);
                    std::lock_guard lock(mutex_);
                    enqueue(job);
                }
            }
    }

    fs::path submission_path(int student, const classroom::Exercise& e) const {
        return opt_.class_dir / roster_.students[static_cast<std::size_t>(student)].id / (e.id() + ".glsl");
    }

    static json outcome_json(const ChildOutcome& o) {
        return {{"end", static_cast<int>(o.end)}, {"exit_status", o.exit_status}, {"signal", o.signal}, {"result", o.result},
                {"err", o.err.substr(0, 8000)}, {"seconds", o.seconds}, {"start_error", o.start_error}};
    }
    static ChildOutcome outcome_from_json(const json& j) {
        auto num = [&](const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : 0.0; };
        auto str = [&](const char* k) { return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : std::string(); };
        return {.end = static_cast<ChildOutcome::End>(std::clamp(static_cast<int>(num("end")), 0, 3)),
                .exit_status = static_cast<int>(num("exit_status")),
                .signal = static_cast<int>(num("signal")),
                .err = str("err"),
                // Stored by an earlier whitted, whose check printed its result on stdout.
                .result = j.contains("result") ? str("result") : str("out"),
                .seconds = num("seconds"),
                .start_error = str("start_error")};
    }

    // --- jobs -------------------------------------------------------------
    std::shared_ptr<Job> make_job(int student, const std::string& owner, const classroom::Exercise& e) {
        auto job = std::make_shared<Job>();
        job->id = new_token();
        job->student = student;
        job->owner = owner;
        job->exercise = &e;
        job->submitted = Clock::now();
        if (student >= 0) {
            job->file = submission_path(student, e);
            job->include_root = opt_.class_dir / owner;
            job->out = opt_.grade_dir / "students" / owner / e.id();
        }
        return job;
    }

    // With mutex_ held. A check the student asked for is their one pending
    // check; one the server makes again (recheck_includers) is not.
    void enqueue(const std::shared_ptr<Job>& job, bool asked = true) {
        waiting_.push_back(job);
        jobs_[job->id] = job;
        if (asked) pending_[job->owner] = job->id;
        wake_.notify_all();
    }

    // The student's other stored files that include `changed`, directly or
    // through another of theirs (an exercise 6 that reuses the student's own
    // trace() of exercise 5): their verdicts were the old file's, so they
    // are checked again, as `whitted grade` checks every file. Each at most
    // once in the queue. True if there were any.
    bool recheck_includers(int student, const std::string& owner, const classroom::Exercise& changed) {
        static const std::regex include_re(R"re(^[ \t]*#[ \t]*include[ \t]*"([^"]*)")re");
        std::map<std::string, std::set<const classroom::Exercise*>> included_by;  // file name -> the exercises whose file includes it
        for (const auto& e : exercises_) {
            std::istringstream text(read_whole(submission_path(student, e)));
            for (std::string line; std::getline(text, line);) {
                std::smatch m;
                if (std::regex_search(line, m, include_re)) included_by[fs::path(m[1].str()).filename().string()].insert(&e);
            }
        }
        std::set<const classroom::Exercise*> stale;
        std::vector<const classroom::Exercise*> todo = {&changed};
        while (!todo.empty()) {
            const classroom::Exercise* e = todo.back();
            todo.pop_back();
            for (const classroom::Exercise* by : included_by[e->id() + ".glsl"])
                if (by != &changed && stale.insert(by).second) todo.push_back(by);
        }
        for (const classroom::Exercise* e : stale) {
            {
                std::lock_guard storage(storage_);
                students_tree_->folder(owner).folder(e->id()).remove_file("outcome.json");
            }
            std::lock_guard lock(mutex_);
            latest_.erase({student, e->number});
            const bool queued = std::any_of(waiting_.begin(), waiting_.end(),
                                            [&](const auto& w) { return w->student == student && w->exercise == e; });
            if (!queued) enqueue(make_job(student, owner, *e), false);
        }
        return !stale.empty();
    }

    // With mutex_ held: 1 for the next to start, 0 when running or done.
    int position(const Job& job) const {
        if (job.state != Job::State::Queued) return 0;
        int k = 1;
        for (const auto& w : waiting_) {
            if (w.get() == &job) return k;
            ++k;
        }
        return 0;
    }

    ChildCommand command_for(const std::shared_ptr<Job>& job) {
        ChildCommand c = classroom::check_command({.exercise = job->exercise, .file = job->file, .out = job->out,
                                                   .include_root = job->include_root, .manifest = opt_.manifest,
                                                   .timeout = opt_.timeout, .backend = opt_.backend, .limit = limit_});
        c.fd3 = [this, job]() -> int {
            // As grade does: what an earlier check left goes first.
            std::lock_guard lock(storage_);
            if (job->student >= 0) {
                const OutputTree folder = students_tree_->folder(job->owner).folder(job->exercise->id());
                folder.remove_file("outcome.json");
                return classroom::fresh_report_folder(folder, *job->exercise);
            }
            return OutputTree::open(job->out, "the check's folder", inputs_).duplicate_for_child();
        };
        return c;
    }

    void finish(const std::shared_ptr<Job>& job, const ChildOutcome& o) {
        const classroom::Submission sub{.student = job->owner, .exercise = job->exercise, .file = job->file,
                                        .relative = job->owner + "/" + job->exercise->id() + ".glsl",
                                        .include_root = job->include_root};
        const classroom::GradedSubmission g = classroom::grade_outcome(sub, o, limit_);
        json report = g.check.is_object() ? g.check : json{{"pass", false}, {"problem", g.first_hint}, {"first_hint", g.first_hint},
                                                             {"failing", g.failing}, {"probes", json::array()},
                                                             {"views", json::array()}};
        report["verdict"] = classroom::result_name(g.result);
        std::vector<std::pair<std::string, std::string>> paths = {
            {fs::absolute(job->file).string(), job->exercise->id() + ".glsl"},
            {display_path(job->file), job->exercise->id() + ".glsl"},
            {fs::absolute(job->out).string(), "images"},
            {job->out.string(), "images"},
            {display_path(job->out), "images"}};
        for (const auto& p : library_paths_) paths.push_back(p);
        if (!job->work.empty()) paths.push_back({job->work.string() + "/", ""});
        // Where the server keeps the class, in every form a message may
        // write it (as given, absolute, resolved, as displayed): a missing
        // "sub/x.glsl" is named as the student wrote it, never by the
        // server's folders.
        const auto forms = [](const fs::path& d) {
            std::error_code ec;
            std::set<std::string> f = {d.string(), fs::absolute(d, ec).string(), display_path(d)};
            const fs::path c = fs::weakly_canonical(d, ec);
            if (!ec) f.insert(c.string());
            f.erase("");
            f.erase(".");
            return f;
        };
        for (const auto& [dir, shown] : std::vector<std::pair<fs::path, std::string>>{
                 {job->include_root, "your folder"}, {opt_.class_dir, "the class"}, {opt_.grade_dir, "the class's grades"}}) {
            if (dir.empty()) continue;
            // A relative name only for the student's own folder ("cls/ann/"):
            // the class's alone ("lib/", "c/") could be a library name or
            // any word of a message. The folder itself by its absolute name.
            for (const auto& f : forms(dir))
                if (f.front() == '/' || dir == job->include_root) paths.push_back({f + "/", ""});
            for (const auto& f : forms(dir))
                if (f.front() == '/') paths.push_back({f, shown});
        }
        scrub(report, paths);
        std::map<std::string, std::string> images;
        if (job->student < 0)
            for (std::size_t k = 0; k < job->exercise->views.size(); ++k)
                for (const char* kind : {"yours", "solution", "diff"}) {
                    std::string png = read_whole(job->out / (job->exercise->views[k].name + "-" + kind + ".png"));
                    if (!png.empty()) images[std::to_string(k) + "/" + kind] = std::move(png);
                }
        if (!job->work.empty()) {
            std::error_code ec;
            fs::remove_all(job->work, ec);
        }
        if (job->student >= 0) {
            std::lock_guard lock(storage_);
            try {
                students_tree_->folder(job->owner).folder(job->exercise->id()).write_file("outcome.json", outcome_json(o).dump(), "check outcome");
                if (!students_tree_->folder(job->owner).folder(job->exercise->id()).has("report.txt"))
                    students_tree_->folder(job->owner).folder(job->exercise->id()).write_file(
                        "report.txt", "exercise " + std::to_string(job->exercise->number) + ": " + job->exercise->title + "\nchecking " +
                                          sub.relative + "\n" + classroom::verdict_line(g) + "\n", "report");
            } catch (const Error& e) {
                log("cannot store the outcome of " + job->owner + "/" + job->exercise->id() + ": " + e.what());
            }
        }
        // In the gradebook on disk before the student hears the verdict: a
        // teacher (or a test) who reads it once every answer is in finds them all.
        if (job->student >= 0) {
            {
                std::lock_guard lock(mutex_);
                latest_[{job->student, job->exercise->number}] = o;
            }
            write_gradebook();
        }
        {
            std::lock_guard lock(mutex_);
            job->state = Job::State::Done;
            job->check_seconds = o.seconds;
            job->report = std::move(report);
            job->verdict = classroom::result_name(g.result);
            job->images = std::move(images);
            if (pending_.count(job->owner) && pending_[job->owner] == job->id) pending_.erase(job->owner);
            done_.push_back(job->id);
            while (done_.size() > kMaxJobsKept) {
                jobs_.erase(done_.front());
                done_.pop_front();
            }
            ++checks_done_;
        }
        if (!opt_.quiet)
            log("check " + job->exercise->id() + " by " + (job->student >= 0 ? job->owner : std::string("a visitor")) + ": " +
                job->verdict + " in " + std::to_string(o.seconds).substr(0, 4) + " s");
    }

    void dispatcher() {
        std::map<std::size_t, std::shared_ptr<Job>> running;
        std::size_t next_index = 0;
        run_child_feed(
            [&](ChildCommand& c, std::size_t& index, bool idle) {
                std::unique_lock lock(mutex_);
                if (idle && waiting_.empty() && !stopping_) wake_.wait_for(lock, std::chrono::milliseconds(200));
                if (stopping_) return ChildFeed::Done;
                if (waiting_.empty()) return ChildFeed::Wait;
                auto job = waiting_.front();
                waiting_.pop_front();
                job->state = Job::State::Running;
                job->queued_seconds = seconds_since(job->submitted);
                lock.unlock();
                index = next_index++;
                running[index] = job;
                c = command_for(job);
                return ChildFeed::Next;
            },
            opt_.jobs,
            [&](std::size_t index, const ChildOutcome& o) {
                auto job = running[index];
                running.erase(index);
                try {
                    finish(job, o);
                } catch (const std::exception& e) {
                    log(std::string("a check could not be recorded: ") + e.what());
                    std::lock_guard lock(mutex_);
                    job->state = Job::State::Done;
                    job->verdict = "error";
                    // What the page shows of a check it cannot show: the problem and the hint.
                    const std::string hint = "the server could not record this check; try again";
                    job->report = {{"pass", false},       {"verdict", "error"},         {"problem", hint},
                                   {"first_hint", hint}, {"probes", json::array()}, {"views", json::array()}};
                    pending_.erase(job->owner);
                }
            });
    }

    // --- the gradebook -------------------------------------------------------
    classroom::Gradebook gradebook() {
        const auto list = classroom::find_submissions(opt_.class_dir, exercises_, {}, nullptr, std::nullopt);
        classroom::Gradebook book{.directory = opt_.class_dir.filename().string(), .skipped = list.skipped, .students = list.students,
                                  .jobs = opt_.jobs, .timeout = opt_.timeout, .limit = limit_};
        std::map<std::string, int> index;
        for (std::size_t i = 0; i < roster_.students.size(); ++i) index[roster_.students[i].id] = static_cast<int>(i);
        std::lock_guard lock(mutex_);
        for (const auto& s : list.submissions) {
            classroom::GradedSubmission g;
            auto it = index.find(s.student);
            const auto found = it == index.end() ? latest_.end() : latest_.find({it->second, s.exercise->number});
            if (found != latest_.end()) {
                g = classroom::grade_outcome(s, found->second, limit_);
            } else {
                g.submission = s;
                g.result = classroom::GradedSubmission::Result::Error;
                g.failing = "not checked yet";
                g.first_hint = "waiting for its check";
            }
            g.report = "students/" + classroom::student_folder(s.student) + "/" + s.exercise->id() + "/report.txt";
            book.graded.push_back(std::move(g));
        }
        return book;
    }

    void write_gradebook() {
        try {
            // The snapshot taken under the writers' lock: two checks ending
            // together could otherwise write theirs in the wrong order, the
            // older last (storage_ before mutex_, as everywhere).
            std::lock_guard lock(storage_);
            const classroom::Gradebook book = gradebook();
            grade_tree_->write_files({{"gradebook.csv", classroom::gradebook_csv(book)},
                                      {"skipped.csv", classroom::skipped_csv(book)},
                                      {"gradebook.json", classroom::gradebook_json(book).dump(2, ' ', false, json::error_handler_t::replace) + "\n"}},
                                     "gradebook");
        } catch (const Error& e) {
            log(std::string("cannot write the gradebook: ") + e.what());
        }
    }

    // --- HTTP ----------------------------------------------------------------
    static void send_json(httplib::Response& res, int status, const json& j) {
        res.status = status;
        res.set_content(j.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
    }
    static void refuse(httplib::Response& res, int status, const std::string& message) { send_json(res, status, {{"error", message}}); }

    // Who sent the request: a student's index, the teacher, or nobody.
    std::optional<int> who(const httplib::Request& req) const {
        const std::string auth = req.get_header_value("Authorization");
        if (auth.rfind("Bearer ", 0) != 0) return std::nullopt;
        return roster_.who(std::string_view(auth).substr(7));
    }
    bool class_mode() const { return !opt_.class_dir.empty(); }

    // Host and Origin: requests for another host name (DNS rebinding) and
    // state-changing requests from another page are refused.
    bool allowed_host(const std::string& host) const {
        if (!loopback_) return true;
        const std::string port = ":" + std::to_string(port_);
        for (const char* h : {"127.0.0.1", "localhost", "[::1]"})
            if (host == std::string(h) + port) return true;
        for (const auto& o : opt_.origins)
            if (o.size() > 7 && (o.substr(o.find("://") + 3) == host)) return true;
        return false;
    }
    bool allowed_origin(const httplib::Request& req) const {
        const std::string origin = req.get_header_value("Origin");
        if (origin.empty()) return false;  // every browser sends one with a POST
        if (origin == "http://" + req.get_header_value("Host")) return true;
        for (const auto& o : opt_.origins)
            if (origin == o) return true;
        return false;
    }

    bool rate_ok(const std::string& key, int& retry_after) {
        auto& times = starts_[key];
        const auto now = Clock::now();
        while (!times.empty() && now - times.front() > std::chrono::seconds(60)) times.pop_front();
        if (static_cast<int>(times.size()) >= opt_.per_minute) {
            retry_after = std::max(1, 60 - static_cast<int>(std::chrono::duration_cast<std::chrono::seconds>(now - times.front()).count()));
            return false;
        }
        times.push_back(now);
        return true;
    }

    void post_check(const httplib::Request& req, httplib::Response& res);
    void get_job(const httplib::Request& req, httplib::Response& res);
    void get_image(const httplib::Request& req, httplib::Response& res);
    void get_mine(const httplib::Request& req, httplib::Response& res);
    json job_json(const Job& job) const;
    std::optional<std::string> job_owner(const httplib::Request& req, httplib::Response& res);

    static void log(const std::string& line) {
        static std::mutex m;
        std::lock_guard lock(m);
        std::time_t t = std::time(nullptr);
        std::tm tm{};
        gmtime_r(&t, &tm);
        std::cerr << std::put_time(&tm, "%H:%M:%S ") << printable(line) << std::endl;
    }

    ServeOptions opt_;
    Inputs inputs_;  // what the server read (the course, the tokens): no store or grade folder may replace one
    std::vector<classroom::Exercise> exercises_;
    WebCourse course_;
    std::map<std::string, std::string> pages_;
    std::vector<std::pair<std::string, std::string>> library_paths_;
    double limit_ = 0.0;
    int port_ = 0;
    bool loopback_ = true;
    Roster roster_;
    std::unique_ptr<OutputTree> class_tree_, grade_tree_, students_tree_;

    std::mutex mutex_;  // everything below
    std::condition_variable wake_;
    std::deque<std::shared_ptr<Job>> waiting_;
    std::map<std::string, std::shared_ptr<Job>> jobs_;
    std::deque<std::string> done_;
    std::map<std::string, std::string> pending_;  // owner -> the job not yet done
    std::map<std::string, std::deque<Clock::time_point>> starts_;
    std::map<std::pair<int, int>, ChildOutcome> latest_;  // (student, exercise) -> the last check
    std::uint64_t checks_done_ = 0;
    std::size_t reserved_ = 0;  // places in the queue taken by requests still storing their file
    bool stopping_ = false;
    std::mutex storage_;  // writes under DIR and DIR-grade
};

thread_local std::string t_who;  // for the request's log line

// Whether binding ADDR:PORT (without SO_REUSEPORT) fails because it is taken.
bool port_in_use(const std::string& bind, int port) {
    addrinfo hints{};
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_NUMERICSERV | AI_PASSIVE;
    addrinfo* found = nullptr;
    if (::getaddrinfo(bind.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found) return false;
    bool in_use = false;
    const int fd = ::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol);
    if (fd >= 0) {
        const int yes = 1;
        ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
        in_use = ::bind(fd, found->ai_addr, found->ai_addrlen) != 0 && errno == EADDRINUSE;
        ::close(fd);
    }
    // A bind refused for the connections a stopped server left in TIME_WAIT
    // (its own, for a minute) is no other server: only one that answers a
    // connection is. A wildcard address is asked on the loopback.
    if (in_use) {
        sockaddr_storage addr{};
        std::memcpy(&addr, found->ai_addr, std::min<std::size_t>(found->ai_addrlen, sizeof addr));
        if (addr.ss_family == AF_INET) {
            auto* a = reinterpret_cast<sockaddr_in*>(&addr);
            if (a->sin_addr.s_addr == htonl(INADDR_ANY)) a->sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        } else if (addr.ss_family == AF_INET6) {
            auto* a = reinterpret_cast<sockaddr_in6*>(&addr);
            if (IN6_IS_ADDR_UNSPECIFIED(&a->sin6_addr)) a->sin6_addr = in6addr_loopback;
        }
        const int probe = ::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol);
        in_use = probe >= 0 && ::connect(probe, reinterpret_cast<sockaddr*>(&addr), found->ai_addrlen) == 0;
        if (probe >= 0) ::close(probe);
    }
    ::freeaddrinfo(found);
    return in_use;
}

// cpp-httplib 0.11 listens with a backlog of 5 (CPPHTTPLIB_LISTEN_BACKLOG,
// fixed when Debian built the library): a class that presses Check at once
// would see connections reset. Linux lets listen() be called again on the
// listening socket with a longer backlog: find it among this process's
// descriptors (the one listening on `port`) and do so.
void widen_backlog(int port) {
    for (int fd = 3; fd < 1024; ++fd) {
        int listening = 0;
        socklen_t len = sizeof listening;
        if (::getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &len) != 0 || !listening) continue;
        if (local_port(fd) == port) ::listen(fd, SOMAXCONN);
    }
}

json Server::job_json(const Job& job) const {
    json j = {{"job", job.id}, {"exercise", job.exercise->number}};
    switch (job.state) {
        case Job::State::Queued:
            j["state"] = "queued";
            j["position"] = position(job);
            j["waiting"] = waiting_.size();
            break;
        case Job::State::Running:
            j["state"] = "running";
            j["position"] = 0;
            j["seconds"] = seconds_since(job.submitted) - job.queued_seconds;
            break;
        case Job::State::Done:
            j["state"] = "done";
            j["verdict"] = job.verdict;
            j["report"] = job.report;
            j["queued_seconds"] = job.queued_seconds;
            j["check_seconds"] = job.check_seconds;
            json images = json::array();
            for (std::size_t k = 0; k < job.exercise->views.size(); ++k) {
                json v = {{"view", job.exercise->views[k].name}};
                for (const char* kind : {"yours", "solution", "diff"}) {
                    const bool have = job.student >= 0 ? true : job.images.count(std::to_string(k) + "/" + kind) > 0;
                    v[kind] = have ? json("/api/jobs/" + job.id + "/images/" + std::to_string(k) + "/" + kind) : json(nullptr);
                }
                images.push_back(v);
            }
            j["images"] = images;
            break;
    }
    return j;
}

void Server::post_check(const httplib::Request& req, httplib::Response& res) {
    int student = -1;
    std::string owner = req.remote_addr;
    if (class_mode()) {
        const auto w = who(req);
        if (!w) return refuse(res, 401, "sign in with your token first (the teacher gave it to you)");
        if (*w == Roster::kTeacher) return refuse(res, 403, "the teacher's token checks nothing; sign in as a student");
        student = *w;
        owner = roster_.students[static_cast<std::size_t>(student)].id;
        t_who = owner;
    }
    json body;
    try {
        body = json::parse(req.body);
    } catch (const json::exception&) {
        return refuse(res, 400, "the request is not JSON; send {\"exercise\": N, \"source\": \"...\"}");
    }
    if (!body.is_object() || !body.contains("exercise") || !body["exercise"].is_number_integer() || !body.contains("source") ||
        !body["source"].is_string())
        return refuse(res, 400, "send {\"exercise\": N, \"source\": \"...\"}: exercise a number, source the shader's text");
    const long long number = body["exercise"].get<long long>();
    const classroom::Exercise* exercise = nullptr;
    for (const auto& e : exercises_)
        if (e.number == number) exercise = &e;
    if (!exercise) return refuse(res, 404, "no exercise " + body["exercise"].dump().substr(0, 40) + " (whitted check --list lists them)");
    const std::string source = body["source"].get<std::string>();
    if (source.size() > kMaxSource)
        return refuse(res, 413, "the shader is " + std::to_string(source.size() >> 10) + " KiB, more than the " +
                                    std::to_string(kMaxSource >> 10) + " KiB a submission may be");
    if (source.find('\0') != std::string::npos) return refuse(res, 400, "the shader holds a NUL byte; a shader is text");

    std::unique_lock lock(mutex_);
    if (pending_.count(owner))
        return refuse(res, 429, "your previous check is not finished yet; wait for its verdict");
    if (static_cast<int>(waiting_.size() + reserved_) >= opt_.queue) {
        res.set_header("Retry-After", "30");
        return refuse(res, 503, "the queue of checks is full (" + std::to_string(waiting_.size()) + " waiting); try again in a minute");
    }
    int retry = 0;
    if (!rate_ok(owner, retry)) {
        res.set_header("Retry-After", std::to_string(retry));
        return refuse(res, 429, "at most " + std::to_string(opt_.per_minute) + " checks a minute; try again in " + std::to_string(retry) + " s");
    }
    // The place in the queue and the student's one pending check are taken
    // now, before the file is written: two requests at once cannot both pass.
    ++reserved_;
    pending_[owner] = "";
    lock.unlock();
    auto job = make_job(student, owner, *exercise);
    try {
        if (student >= 0) {
            // The student's latest submission, whole or not at all. The
            // last verdict goes first: it was the old file's, and a restart
            // that found it would keep it for the new file, never checked.
            std::lock_guard storage(storage_);
            students_tree_->folder(owner).folder(exercise->id()).remove_file("outcome.json");
            {
                std::lock_guard relock(mutex_);
                latest_.erase({student, exercise->number});
            }
            class_tree_->folder(owner).write_file(exercise->id() + ".glsl", source, "submission");
        } else {
            std::error_code ec;
            fs::path tmp = fs::temp_directory_path(ec);
            if (ec) tmp = "/tmp";
            std::string pattern = (tmp / "whitted-serve-XXXXXX").string();
            if (!mkdtemp(pattern.data())) throw EnvironmentError({.reason = "cannot make a temporary folder in " + display_path(tmp)});
            job->work = pattern;
            fs::create_directory(job->work / "in");
            job->file = job->work / "in" / (exercise->id() + ".glsl");
            job->include_root = job->work / "in";
            job->out = job->work / "out";
            OutputTree::open(job->work / "in", "the check's folder", inputs_).write_file(exercise->id() + ".glsl", source, "submission");
        }
    } catch (const Error& e) {
        log(std::string("cannot store a submission: ") + e.what());
        std::lock_guard relock(mutex_);
        --reserved_;
        pending_.erase(owner);
        return refuse(res, 500, "the server could not store your submission; tell your teacher");
    }
    // The new file's row says "waiting for its check" on disk too, not the
    // old file's verdict, should the server be killed before the check ends.
    if (student >= 0) write_gradebook();
    lock.lock();
    --reserved_;
    enqueue(job);
    lock.unlock();
    if (student >= 0) {
        try {
            if (recheck_includers(student, owner, *exercise)) write_gradebook();  // their rows wait too
        } catch (const Error& e) {
            log(std::string("cannot check again the files that include a submission: ") + e.what());
        }
    }
    lock.lock();
    send_json(res, 202, job_json(*job));
}

// Whose jobs a request may see: the signed-in student's, or (no class) the
// visitor's address; none after refusing it.
std::optional<std::string> Server::job_owner(const httplib::Request& req, httplib::Response& res) {
    if (!class_mode()) return req.remote_addr;
    const auto w = who(req);
    if (!w || *w == Roster::kTeacher) {
        refuse(res, 401, "sign in with your token first");
        return std::nullopt;
    }
    return t_who = roster_.students[static_cast<std::size_t>(*w)].id;
}

void Server::get_job(const httplib::Request& req, httplib::Response& res) {
    const auto owner = job_owner(req, res);
    if (!owner) return;
    std::lock_guard lock(mutex_);
    auto it = jobs_.find(req.matches[1].str());
    // Another's job is answered as a job that does not exist.
    if (it == jobs_.end() || it->second->owner != *owner) return refuse(res, 404, "no such check (it may be too old)");
    send_json(res, 200, job_json(*it->second));
}

void Server::get_image(const httplib::Request& req, httplib::Response& res) {
    const auto owner = job_owner(req, res);
    if (!owner) return;
    std::shared_ptr<Job> job;
    {
        std::lock_guard lock(mutex_);
        auto it = jobs_.find(req.matches[1].str());
        if (it == jobs_.end() || it->second->owner != *owner || it->second->state != Job::State::Done)
            return refuse(res, 404, "no such image");
        job = it->second;
    }
    const std::size_t k = std::stoul(req.matches[2].str());
    const std::string kind = req.matches[3].str();
    if (k >= job->exercise->views.size()) return refuse(res, 404, "no such view");
    std::string png;
    if (job->student >= 0) {
        // The names are the manifest's and the roster's, never the request's.
        png = read_whole(opt_.grade_dir / "students" / job->owner / job->exercise->id() / (job->exercise->views[k].name + "-" + kind + ".png"));
    } else {
        std::lock_guard lock(mutex_);
        auto it = job->images.find(std::to_string(k) + "/" + kind);
        if (it != job->images.end()) png = it->second;
    }
    if (png.empty()) return refuse(res, 404, "no such image");
    res.set_content(png, "image/png");
}

void Server::get_mine(const httplib::Request& req, httplib::Response& res) {
    if (!class_mode()) return send_json(res, 200, {{"role", "visitor"}});
    const auto w = who(req);
    if (!w) return refuse(res, 401, "unknown token; check it, or ask your teacher for yours");
    if (*w == Roster::kTeacher) return send_json(res, 200, {{"role", "teacher"}});
    const std::string id = roster_.students[static_cast<std::size_t>(*w)].id;
    t_who = id;
    json subs = json::object();
    for (const auto& e : exercises_) {
        const std::string source = read_whole(submission_path(*w, e));
        if (source.empty()) continue;
        json s = {{"source", source}};
        std::lock_guard lock(mutex_);
        auto it = latest_.find({*w, e.number});
        if (it != latest_.end())
            s["verdict"] = classroom::result_name(classroom::grade_outcome({.student = id, .exercise = &e}, it->second, limit_).result);
        subs[std::to_string(e.number)] = s;
    }
    send_json(res, 200, {{"role", "student"}, {"id", id}, {"submissions", subs}});
}

int Server::run() {
    httplib::Server http;
    http.new_task_queue = [] { return new GrowingPool(kHttpThreads, kMostHttpThreads); };
    http.set_payload_max_length(kMaxBody);
    http.set_read_timeout(kReadTimeout, 0);
    http.set_write_timeout(10, 0);
    http.set_keep_alive_max_count(100);
    http.set_keep_alive_timeout(5);
    loopback_ = opt_.bind == "127.0.0.1" || opt_.bind == "localhost" || opt_.bind == "::1";

    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
        t_who.clear();
        res.set_header("X-Content-Type-Options", "nosniff");
        res.set_header("Referrer-Policy", "no-referrer");
        res.set_header("Cache-Control", "no-store");
        res.set_header("Content-Security-Policy",
                       "default-src 'self'; img-src 'self' blob: data:; style-src 'self' 'unsafe-inline'; frame-ancestors 'none'; "
                       "base-uri 'none'; form-action 'none'");
        const auto handled = [&res](int status, const char* message) {
            refuse(res, status, message);
            return httplib::Server::HandlerResponse::Handled;
        };
        if (!allowed_host(req.get_header_value("Host")))
            return handled(421, "this server answers only to its own address (start it with --origin for another name)");
        if (req.method != "GET" && req.method != "POST") {
            res.set_header("Allow", "GET, POST");
            return handled(405, "only GET and POST");
        }
        if (req.method == "POST" && !allowed_origin(req)) return handled(403, "requests from other pages are refused");
        if (req.method == "POST" && req.get_header_value("Content-Type").rfind("application/json", 0) != 0)
            return handled(415, "send JSON (Content-Type: application/json)");
        return httplib::Server::HandlerResponse::Unhandled;
    });
    auto page = [this](const char* name, const char* type) {
        return [this, name, type](const httplib::Request&, httplib::Response& res) { res.set_content(pages_[name], type); };
    };
    http.Get("/", page("index.html", "text/html; charset=utf-8"));
    http.Get("/app.js", page("app.js", "text/javascript; charset=utf-8"));
    http.Get("/editor.js", page("editor.js", "text/javascript; charset=utf-8"));
    http.Get("/preview-worker.js", page("preview-worker.js", "text/javascript; charset=utf-8"));
    http.Get("/app.css", page("app.css", "text/css; charset=utf-8"));
    http.Get("/api/info", [this](const httplib::Request&, httplib::Response& res) {
        std::lock_guard lock(mutex_);
        send_json(res, 200, {{"mode", class_mode() ? "class" : "open"}, {"jobs", opt_.jobs}, {"queue", opt_.queue},
                             {"waiting", waiting_.size()}, {"per_minute", opt_.per_minute}, {"exercises", course_.index}, {"scenes", course_.scene_index},
                             {"vertex_shader", course_.vertex_shader}});
    });
    http.Get(R"(/api/exercises/(\d{1,4}))", [this](const httplib::Request& req, httplib::Response& res) {
        auto it = course_.exercises.find(std::stoi(req.matches[1].str()));
        if (it == course_.exercises.end()) return refuse(res, 404, "no such exercise");
        send_json(res, 200, it->second.page);
    });
    http.Get(R"(/api/exercises/(\d{1,4})/panorama/(\d{1,2}))", [this](const httplib::Request& req, httplib::Response& res) {
        auto it = course_.exercises.find(std::stoi(req.matches[1].str()));
        const std::size_t k = std::stoul(req.matches[2].str());
        if (it == course_.exercises.end() || k >= it->second.panoramas.size() || it->second.panoramas[k].empty())
            return refuse(res, 404, "no such panorama");
        res.set_content(it->second.panoramas[k], "application/octet-stream");
    });
    http.Get(R"(/api/scenes/([a-z]{1,20}))", [this](const httplib::Request& req, httplib::Response& res) {
        auto it = course_.scenes.find(req.matches[1].str());
        if (it == course_.scenes.end()) return refuse(res, 404, "no such scene");
        send_json(res, 200, it->second.page);
    });
    http.Get(R"(/api/scenes/([a-z]{1,20})/panorama/0)", [this](const httplib::Request& req, httplib::Response& res) {
        auto it = course_.scenes.find(req.matches[1].str());
        if (it == course_.scenes.end() || it->second.panoramas[0].empty()) return refuse(res, 404, "no such panorama");
        res.set_content(it->second.panoramas[0], "application/octet-stream");
    });
    http.Get("/api/me", [this](const httplib::Request& req, httplib::Response& res) { get_mine(req, res); });
    http.Post("/api/check", [this](const httplib::Request& req, httplib::Response& res) { post_check(req, res); });
    http.Get(R"(/api/jobs/([0-9a-f]{32}))", [this](const httplib::Request& req, httplib::Response& res) { get_job(req, res); });
    http.Get(R"(/api/jobs/([0-9a-f]{32})/images/(\d{1,2})/(yours|solution|diff))",
             [this](const httplib::Request& req, httplib::Response& res) { get_image(req, res); });
    http.Get("/api/gradebook", [this](const httplib::Request& req, httplib::Response& res) {
        if (!class_mode()) return refuse(res, 404, "no class: start the server with --class DIR");
        const auto w = who(req);
        if (!w || *w != Roster::kTeacher) return refuse(res, 403, "the gradebook is the teacher's (sign in with the teacher's token)");
        t_who = "(teacher)";
        json book = classroom::gradebook_json(gradebook());
        // The rows without each check's whole report (the teacher reads those in DIR-grade).
        if (book.contains("submissions"))
            for (auto& row : book["submissions"]) row.erase("check");
        json roster = json::array();
        for (const auto& s : roster_.students) roster.push_back(s.id);
        book["roster"] = roster;
        {
            std::lock_guard lock(mutex_);
            book["waiting"] = waiting_.size();
            book["checks_done"] = checks_done_;
        }
        scrub(book, {{fs::absolute(opt_.class_dir).string() + "/", ""}});
        send_json(res, 200, book);
    });
    http.Get("/api/gradebook.csv", [this](const httplib::Request& req, httplib::Response& res) {
        if (!class_mode()) return refuse(res, 404, "no class: start the server with --class DIR");
        const auto w = who(req);
        if (!w || *w != Roster::kTeacher) return refuse(res, 403, "the gradebook is the teacher's");
        res.set_content(classroom::gradebook_csv(gradebook()), "text/csv; charset=utf-8");
    });
    http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
        if (res.body.empty()) {
            const char* what = res.status == 413 ? "the request is too large" : res.status == 404 ? "no such page" : "bad request";
            refuse(res, res.status, what);
        }
    });
    http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "unknown";
        try {
            std::rethrow_exception(ep);
        } catch (const std::exception& e) {
            what = e.what();
        } catch (...) {
        }
        log("internal error: " + what);
        refuse(res, 500, "the server failed on this request (its log says why)");
    });
    // Made once the port is known (below); the logger sees each answer.
    std::unique_ptr<ConnectionDeadline> deadline;
    http.set_logger([this, &deadline](const httplib::Request& req, const httplib::Response& res) {
        if (deadline) deadline->answered(req.remote_addr, req.remote_port);
        // No address: a connection cut before its request was whole (the
        // deadline's own line counts them).
        if (opt_.quiet || req.remote_addr.empty()) return;
        // The method, the path and who; never a header. A path the server
        // does not serve is not written: a token pasted into the address
        // bar would be.
        log(req.remote_addr + " " + req.method + " " + (res.status == 404 ? std::string("(a path not served)") : req.path.substr(0, 200)) +
            " " + std::to_string(res.status) + (t_who.empty() ? "" : " " + t_who));
    });

    if (opt_.port == 0) {
        port_ = http.bind_to_any_port(opt_.bind);
        if (port_ <= 0) throw EnvironmentError({.reason = "cannot listen on " + opt_.bind + " (is it this machine's address?)"});
    } else {
        port_ = opt_.port;
        // cpp-httplib binds with SO_REUSEPORT, so a second server on a port
        // in use would share it without a word: ask the port first.
        if (port_in_use(opt_.bind, opt_.port))
            throw EnvironmentError({.reason = "cannot listen on " + opt_.bind + ":" + std::to_string(opt_.port) + ": the port is in use (another whitted serve?)",
                                    .fix = "try --port with another number, or --port 0 for any"});
        if (!http.bind_to_port(opt_.bind, opt_.port))
            throw EnvironmentError({.reason = "cannot listen on " + opt_.bind + ":" + std::to_string(opt_.port) +
                                              " (is another server on that port? try --port with another number, or --port 0 for any)"});
    }
    widen_backlog(port_);
    deadline = std::make_unique<ConnectionDeadline>(port_, kRequestDeadline, [](const std::string& m) { log(m); });
    const std::string host = opt_.bind.find(':') != std::string::npos ? "[" + opt_.bind + "]" : opt_.bind;
    std::cout << "whitted serve: http://" << (loopback_ ? "127.0.0.1" : host) << ":" << port_ << "/ ("
              << (class_mode() ? "class " + display_path(opt_.class_dir) + ", " + std::to_string(roster_.students.size()) + " students"
                               : std::string("open: no class"))
              << ", " << opt_.jobs << (opt_.jobs == 1 ? " check" : " checks") << " at once, at most " << opt_.queue << " waiting)"
              << std::endl;
    std::thread checks([this] { dispatcher(); });
    // SIGINT and SIGTERM: stop listening, let the running checks end. The
    // handler only writes a byte to a pipe (whatever thread the signal
    // lands on: a sanitizer's runtime has threads of its own), and a thread
    // that reads it stops the server.
    static int stop_pipe[2] = {-1, -1};
    if (::pipe2(stop_pipe, O_CLOEXEC) != 0) throw EnvironmentError({.reason = "cannot make a pipe for the signals"});
    struct sigaction sa {};
    sa.sa_handler = [](int) {
        const char c = 's';
        [[maybe_unused]] const ssize_t n = ::write(stop_pipe[1], &c, 1);
    };
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, nullptr);
    ::sigaction(SIGTERM, &sa, nullptr);
    std::thread stopper([&http, &deadline] {
        char c = 0;
        while (::read(stop_pipe[0], &c, 1) < 0 && errno == EINTR) {
        }
        if (c == 's') {
            http.stop();
            // The connections still open end now, not at their reads' timeouts.
            deadline->cut_all();
        }
    });
    const bool ok = http.listen_after_bind();
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        wake_.notify_all();
    }
    checks.join();
    {
        const char c = 'q';  // the stopper's read ends, if no signal came
        [[maybe_unused]] const ssize_t n = ::write(stop_pipe[1], &c, 1);
    }
    stopper.join();
    if (class_mode()) write_gradebook();
    std::cout << "whitted serve: stopped (" << checks_done_ << " checks)" << std::endl;
    return ok ? 0 : static_cast<int>(ExitCode::Environment);
}

}  // namespace

fs::path web_dir() {
    auto ok = [](const fs::path& d) {
        std::error_code ec;
        return fs::is_regular_file(d / "index.html", ec) && fs::is_regular_file(d / "app.js", ec);
    };
    if (const char* env = std::getenv("WHITTED_WEB_DIR"); env && *env) {
        if (ok(env)) return env;
        throw EnvironmentError({.reason = "WHITTED_WEB_DIR=" + printable(env) + " holds no index.html and app.js"});
    }
    std::error_code ec;
    const auto exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "whitted" / "web";
        if (ok(installed)) return installed;
        const fs::path built = exe.parent_path().parent_path() / "web";  // build/bin/whitted: build/web
        if (ok(built)) return built;
    }
    throw EnvironmentError({.reason = "cannot find the page of whitted serve (index.html and app.js in share/whitted/web beside the program, or "
                                      "the build's web/ folder)",
                            .fix = "build it (cmake --build, which runs npm ci and esbuild) or set WHITTED_WEB_DIR"});
}

int run_server(const ServeOptions& options) {
    ::signal(SIGPIPE, SIG_IGN);
    Server server(options);
    return server.run();
}

}  // namespace whitted::serve
