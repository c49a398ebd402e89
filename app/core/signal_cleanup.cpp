#include "signal_cleanup.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>

namespace whitted {
namespace {

// Fixed storage: a signal handler may not allocate or lock. A slot's path is
// written before its state is published (release) and read after (acquire).
enum class SlotState : int { Free, Claimed, File, Directory };
constexpr std::size_t kSlots = 128;
constexpr std::size_t kPathBytes = 4096;
std::array<std::atomic<int>, kSlots> g_state{};
std::array<std::array<char, kPathBytes>, kSlots> g_path{};

constexpr std::size_t kChildren = 64;
std::array<std::atomic<pid_t>, kChildren> g_group{};

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<pid_t>::is_always_lock_free,
              "the signal handler reads these");

// Set by the first handler to run. A second signal can arrive while it
// cleans up (timeout(1) sends SIGTERM to the process and to its group, and
// a user presses ^C twice) and be delivered to another thread: that one
// must neither end the process early nor clean up twice, so it returns.
std::atomic<bool> g_cleaning{false};

void on_signal(int sig) {
    if (g_cleaning.exchange(true)) return;
    const int saved_errno = errno;
    for (auto& g : g_group) {
        const pid_t group = g.load(std::memory_order_acquire);
        if (group > 0) ::kill(-group, SIGTERM);
    }
    for (std::size_t i = 0; i < kSlots; ++i)
        if (g_state[i].load(std::memory_order_acquire) == static_cast<int>(SlotState::File)) ::unlink(g_path[i].data());
    for (std::size_t i = 0; i < kSlots; ++i)
        if (g_state[i].load(std::memory_order_acquire) == static_cast<int>(SlotState::Directory)) ::rmdir(g_path[i].data());
    // End by the same signal with its default action: the status a shell
    // shows as 128 + sig, and a parent's WIFSIGNALED. The signal is blocked
    // while the handler runs and is delivered as it returns.
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(sig, &dfl, nullptr);
    errno = saved_errno;
    ::raise(sig);
}

}  // namespace

void install_signal_cleanup() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    // Hold the other two off while cleaning up, so one handler runs at a time.
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, s);
    sa.sa_flags = 0;
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        // A signal the caller chose to ignore (nohup, a shell's background
        // job without job control) stays ignored.
        if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(s, &sa, nullptr);
    }
}

SignalsHeld::SignalsHeld() {
    sigset_t held;
    sigemptyset(&held);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&held, s);
    pthread_sigmask(SIG_BLOCK, &held, &old_);
}

SignalsHeld::~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

int remove_on_signal(const std::filesystem::path& path, bool directory) {
    const std::string& s = path.native();
    if (s.size() + 1 > kPathBytes) return -1;
    for (std::size_t i = 0; i < kSlots; ++i) {
        int expected = static_cast<int>(SlotState::Free);
        if (!g_state[i].compare_exchange_strong(expected, static_cast<int>(SlotState::Claimed), std::memory_order_acq_rel))
            continue;
        std::memcpy(g_path[i].data(), s.c_str(), s.size() + 1);
        g_state[i].store(static_cast<int>(directory ? SlotState::Directory : SlotState::File), std::memory_order_release);
        return static_cast<int>(i);
    }
    return -1;
}

void forget_on_signal(int slot) {
    if (slot < 0 || static_cast<std::size_t>(slot) >= kSlots) return;
    g_state[static_cast<std::size_t>(slot)].store(static_cast<int>(SlotState::Free), std::memory_order_release);
}

void terminate_group_on_signal(pid_t group) {
    for (auto& g : g_group) {
        pid_t expected = 0;
        if (g.compare_exchange_strong(expected, group, std::memory_order_acq_rel)) return;
    }
}

void forget_group(pid_t group) {
    for (auto& g : g_group) {
        pid_t expected = group;
        if (g.compare_exchange_strong(expected, 0, std::memory_order_acq_rel)) return;
    }
}

}  // namespace whitted
