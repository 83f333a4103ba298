#include "sim/sweep/runner.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <spawn.h>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <fmt/format.h>

#include "sim/config/config.h"
#include "sim/sweep/point_plan.h"
#include "sim/sweep/progress.h"
#include "sim/sweep/results.h"
#include "sim/trace/atomic_file.h"
#include "sim/trace/folder_lock.h"

extern char** environ;

namespace gap8::sweep {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Appends whole lines: one write(2) a line on an O_APPEND descriptor, so that a reader (or a process
/// killed meanwhile) sees each row entirely or not at all.
class LineAppender {
  public:
    explicit LineAppender(const std::string& path) : path_(path) {
        fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0)
            throw config::ConfigError(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
    }
    ~LineAppender() {
        if (fd_ >= 0) ::close(fd_);
    }
    LineAppender(const LineAppender&) = delete;
    LineAppender& operator=(const LineAppender&) = delete;
    void append(const std::string& line) {
        const ssize_t n = ::write(fd_, line.data(), line.size());
        if (n != static_cast<ssize_t>(line.size()))
            throw config::ConfigError(
                fmt::format("{}: cannot write: {}", path_, std::strerror(n < 0 ? errno : ENOSPC)));
    }

  private:
    std::string path_;
    int fd_ = -1;
};

struct Running {
    size_t point = 0;
    std::string out, err;
    PlanSummary plan;
    Clock::time_point started;
};

pid_t spawn_point(const std::string& exe, const std::string& point_file, const std::string& out,
                  const std::string& err) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> args = {exe, "run", point_file, "--json"};
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw config::ConfigError(fmt::format("cannot start {}: {}", exe, std::strerror(rc)));
    return pid;
}

/// Refuses a DIR that holds another sweep's results, another shard's, or another build's.
void check_manifest(const nlohmann::json& old, const nlohmann::ordered_json& ours, const std::string& dir) {
    const auto differ = [&](const char* what, const nlohmann::json& a, const nlohmann::json& b) {
        return config::ConfigError(fmt::format(
            "{}/sweep.json: this folder holds the results of {} {}, this run is {} {}: results would mix; "
            "use another -o DIR (or remove this one)",
            dir, what, a.is_string() ? a.get<std::string>() : a.dump(), what,
            b.is_string() ? b.get<std::string>() : b.dump()));
    };
    if (old["sweep_hash"] != ours["sweep_hash"]) throw differ("sweep", old["sweep_hash"], ours["sweep_hash"]);
    if (old["gap8sim"].value("commit", "") != ours["gap8sim"]["commit"])
        throw differ("gap8sim commit", old["gap8sim"].value("commit", ""), ours["gap8sim"]["commit"]);
    if (old["shard"] != ours["shard"]) throw differ("shard", old["shard"], ours["shard"]);
}

} // namespace

RunnerSummary run_sweep(const SweepFile& s, const RunnerOptions& o) {
    const auto started = Clock::now();
    RunnerSummary summary;
    // Everything is expanded and resolved before anything runs: a bad key fails the sweep at once.
    const std::vector<Point> points = expand(s);
    std::vector<ResolvedPoint> resolved;
    std::vector<std::string> hashes;
    std::map<std::string, size_t> by_hash;
    for (const Point& p : points) {
        resolved.push_back(resolve_point(p, s.path));
        const auto [it, fresh] = by_hash.emplace(resolved.back().hash, p.index);
        if (!fresh)
            throw config::ConfigError(fmt::format("{}: points {} and {} are the same run ({} and {})", s.path,
                                                  it->second, p.index, params_text(points[it->second]),
                                                  params_text(p)));
        hashes.push_back(resolved.back().hash);
    }
    summary.points = points.size();
    const std::string& dir = o.out_dir;
    fs::create_directories(dir + "/points");
    fs::create_directories(dir + "/.work");
    const trace::FolderLock lock(dir);
    const nlohmann::ordered_json manifest =
        manifest_json(s.path, sweep_hash(hashes), points.size(), s.param_names,
                      o.sharded ? std::optional(o.shard.text()) : std::nullopt, o.version, o.commit);
    if (const auto old = read_manifest(dir))
        check_manifest(*old, manifest, dir);
    else
        write_manifest(dir, manifest);

    // What is done already: an "ok" row whose configuration hash is a point of this sweep.
    std::vector<Row> rows;
    std::set<size_t> done;
    for (Row& row : read_rows(dir + "/results.jsonl")) {
        const auto it = by_hash.find(row.value("config_hash", ""));
        if (it == by_hash.end() || row.value("status", "") != "ok" || done.count(it->second)) continue;
        row["point"] = it->second;
        done.insert(it->second);
        rows.push_back(std::move(row));
    }
    write_results(dir, rows, s.param_names); // the kept rows, whole; new ones are appended to them

    std::vector<size_t> todo;
    for (const Point& p : points) {
        if (!o.shard.contains(p.index)) continue;
        ++summary.selected;
        if (done.count(static_cast<size_t>(p.index))) {
            ++summary.skipped;
            continue;
        }
        todo.push_back(static_cast<size_t>(p.index));
    }
    auto point_file = [&](size_t i) { return fmt::format("{}/points/{:04}.yaml", dir, i); };
    for (const Point& p : points)
        if (o.shard.contains(p.index)) {
            trace::AtomicFile f(point_file(static_cast<size_t>(p.index)));
            f.write(fmt::format("# point {} of {}: {}\n", p.index, s.path, params_text(p)) +
                    resolved[static_cast<size_t>(p.index)].run_file);
            f.commit();
        }

    LineAppender jsonl(dir + "/results.jsonl"), csv(dir + "/results.csv");
    Progress progress(o.progress, o.progress_bar, todo.size());
    std::map<pid_t, Running> running;
    size_t next = 0;
    bool signalled = false;
    const size_t jobs = static_cast<size_t>(std::max(o.jobs, 1));
    const auto stopping = [&] { return o.stop && *o.stop; };
    while (next < todo.size() || !running.empty()) {
        while (!stopping() && running.size() < jobs && next < todo.size()) {
            const size_t i = todo[next++];
            Running r{.point = i,
                      .out = fmt::format("{}/.work/{:04}.out", dir, i),
                      .err = fmt::format("{}/.work/{:04}.err", dir, i),
                      .plan = plan_point(points[i], resolved[i]),
                      .started = Clock::now()};
            const pid_t pid = spawn_point(o.executable, point_file(i), r.out, r.err);
            running.emplace(pid, std::move(r));
        }
        if (stopping() && !signalled) {
            for (const auto& [pid, r] : running)
                ::kill(pid, SIGTERM);
            signalled = true;
            next = todo.size();
        }
        int st = 0;
        const pid_t pid = ::waitpid(-1, &st, WNOHANG);
        if (pid <= 0) {
            progress.tick();
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            continue;
        }
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        Running r = std::move(it->second);
        running.erase(it);
        ChildOutcome child{.exit_status = WIFEXITED(st) ? WEXITSTATUS(st) : -1,
                           .signal = WIFSIGNALED(st) ? WTERMSIG(st) : 0,
                           .out = read_all(r.out),
                           .err = read_all(r.err)};
        fs::remove(r.out);
        fs::remove(r.err);
        // A point stopped by the sweep's own stop is not a result: it runs again next time.
        if (signalled && (child.exit_status == 130 || child.signal == SIGTERM || child.signal == SIGINT))
            continue;
        Row row = make_row(points[r.point], resolved[r.point], r.plan, child, o.version, o.commit);
        jsonl.append(row.dump() + "\n");
        csv.append(csv_line(row, s.param_names));
        const double seconds = std::chrono::duration<double>(Clock::now() - r.started).count();
        progress.point_done(points[r.point], row, seconds);
        ++summary.ran;
        rows.push_back(std::move(row));
    }
    progress.finish();
    summary.interrupted = stopping();
    write_results(dir, rows, s.param_names);
    std::error_code ec;
    fs::remove(dir + "/.work", ec);
    for (const Row& row : rows)
        if (row.value("status", "") != "ok" && o.shard.contains(row["point"].get<int>())) ++summary.failed;
    rusage ru{};
    getrusage(RUSAGE_CHILDREN, &ru);
    summary.child_cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                          static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
    summary.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
    return summary;
}

} // namespace gap8::sweep
