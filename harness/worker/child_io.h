// What the worker's parent and children share: the answer frame, pipes read against a deadline,
// the child's limits, and the words for how a child ended. Internal to harness/worker.
#pragma once
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <initializer_list>
#include <string>

#include "harness/worker/worker.h"

namespace ff::child_io {

// The child's answer: "FFW1", one tag byte, u64 body length (little-endian), then the body.
// 'O' = the payload, 'U' = "unsupported: ..." text, 'X' = text of another failure,
// 'M' = an allocation failed (the per-case memory limit).
inline constexpr char kFrameMagic[4] = {'F', 'F', 'W', '1'};
inline constexpr std::size_t kFrameHeader = 4 + 1 + 8;
inline constexpr std::size_t kStderrTailBytes = 4096;

using Clock = std::chrono::steady_clock;

std::string frame(char tag, const std::string& body);
// Writes everything or _exits the child (the parent went away).
void write_all(int fd, const char* p, std::size_t n);
// Writes the frame of an exception caught in a child and returns the exit code it should use:
// 0 for "unsupported: ...", 1 otherwise.
int answer_exception(int fd);

// In the child after fork: stderr/stdout to errFd, no core files, SIGKILL when the parent dies,
// the address-space limit (RLIMIT_AS: the size at fork plus maxMemoryBytes) when maxMemoryBytes > 0,
// default signal dispositions.
void prepare_child(int errFd, std::size_t maxMemoryBytes);

// In a child: closes every descriptor above stderr except `keep`, so that no child holds the write
// end of another child's pipe (the parent sees a child's death as EOF only when no copy is left).
void close_other_fds(std::initializer_list<int> keep);

Clock::time_point deadline_after(double seconds);
int ms_left(Clock::time_point deadline);
// Appends what is readable; false at EOF or on an error other than EINTR/EAGAIN.
bool drain(int fd, std::string& into);
void keep_tail(std::string& s);
std::string tail_of(const std::string& s);
// Reaps the child before the deadline; false if it is still running then.
bool reap(pid_t pid, Clock::time_point deadline, int& status);
// SIGKILL and reap.
void kill_and_reap(pid_t pid);
std::string signal_text(int sig);
void close_fd(int& fd);
std::string mib(std::size_t bytes);

// Turns a child's exit status and its complete frame into status and message; for tag 'O' the
// body goes to `payload` and the status is Ok (the caller decodes it).
void classify(int status, const std::string& answer, std::size_t maxMemoryBytes, WorkerResult& r, std::string& payload);

}  // namespace ff::child_io
