// What a process must undo when SIGINT, SIGTERM or SIGHUP ends it: the
// temporary files of outputs not yet renamed into place, and the child
// processes it started. The handler only unlinks, removes and kills (all
// async-signal-safe), then ends the process by the same signal, so a shell
// reports 128 + the signal's number and a script's loop stops as it should.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <filesystem>

namespace whitted {

// Installs the handler for SIGINT, SIGTERM and SIGHUP (once, at start).
void install_signal_cleanup();

// A path the handler removes if a signal ends the process before
// forget_on_signal(slot) is called; a directory is removed after the files.
// Returns a slot (or -1 when every slot is taken: the path is then only
// removed by the normal error paths).
int remove_on_signal(const std::filesystem::path& path, bool directory = false);
void forget_on_signal(int slot);

// Holds SIGINT, SIGTERM and SIGHUP off in this thread while it lives: for
// the few steps between creating a file and registering it.
class SignalsHeld {
public:
    SignalsHeld();
    ~SignalsHeld();
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t old_;
};

// A process group (a child started in its own group, with its own children)
// the handler sends SIGTERM, so that each of its processes runs its own
// cleanup (a `whitted check` removes its temporary files) before it ends.
void terminate_group_on_signal(pid_t group);
void forget_group(pid_t group);

}  // namespace whitted
