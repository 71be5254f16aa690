/// @file process_pool.hpp
/// @brief Runs independent jobs in worker processes (fork) and collects one
/// text line of result per job.
///
/// Layer: examples/fowt (POSIX). Why processes and not threads: Debian's Ipopt
/// 3.11 uses the sequential MUMPS, which keeps global state and is not
/// thread-safe, so concurrent solves in one process are unsafe
/// (docs/decisions/aep-processes.md). Each worker runs a contiguous chunk of jobs
/// in order (so a job can warm-start from its neighbour) and writes one line per
/// job to a pipe. A job whose worker dies is reported as missing, never dropped
/// silently.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <tide/core/error.hpp>

namespace fowt {

/// Result lines per job ("" where the worker died before reporting it).
/// @param run_chunk runs jobs [first, last) in order and calls emit(job, line) after each
inline std::vector<std::string> run_in_processes(
    int jobs, int workers,
    const std::function<void(int first, int last, const std::function<void(int, const std::string&)>& emit)>&
        run_chunk) {
  TIDE_CHECK(jobs >= 0 && workers >= 1, tide::OptionError,
             "process pool: " << jobs << " jobs on " << workers << " workers; expected >= 1 worker");
  std::vector<std::string> lines(static_cast<std::size_t>(jobs));
  workers = std::min(workers, std::max(jobs, 1));
  if (workers == 1) {
    run_chunk(0, jobs, [&](int j, const std::string& line) { lines[static_cast<std::size_t>(j)] = line; });
    return lines;
  }
  std::vector<pid_t> pids;
  std::vector<int> fds;
  for (int w = 0; w < workers; ++w) {
    const int first = jobs * w / workers, last = jobs * (w + 1) / workers;
    int fd[2];
    TIDE_CHECK(pipe(fd) == 0, tide::Error, "process pool: pipe() failed");
    std::fflush(nullptr);
    const pid_t pid = fork();
    TIDE_CHECK(pid >= 0, tide::Error, "process pool: fork() failed");
    if (pid == 0) {
      close(fd[0]);
      int code = 0;
      try {
        run_chunk(first, last, [&](int j, const std::string& line) {
          const std::string msg = std::to_string(j) + " " + line + "\n";
          std::size_t off = 0;
          while (off < msg.size()) {
            const ssize_t k = write(fd[1], msg.data() + off, msg.size() - off);
            if (k <= 0) break;
            off += static_cast<std::size_t>(k);
          }
        });
      } catch (...) {
        code = 3;
      }
      close(fd[1]);
      _exit(code);
    }
    close(fd[1]);
    pids.push_back(pid);
    fds.push_back(fd[0]);
  }
  for (std::size_t w = 0; w < fds.size(); ++w) {
    std::string buffer;
    char chunk[4096];
    ssize_t k;
    while ((k = read(fds[w], chunk, sizeof chunk)) > 0) buffer.append(chunk, static_cast<std::size_t>(k));
    close(fds[w]);
    int status = 0;
    waitpid(pids[w], &status, 0);
    std::size_t pos = 0;
    while (pos < buffer.size()) {
      const std::size_t end = buffer.find('\n', pos);
      if (end == std::string::npos) break;
      const std::string line = buffer.substr(pos, end - pos);
      pos = end + 1;
      const std::size_t space = line.find(' ');
      const int j = std::stoi(line.substr(0, space));
      if (j >= 0 && j < jobs) lines[static_cast<std::size_t>(j)] = line.substr(space + 1);
    }
  }
  return lines;
}

}  // namespace fowt
