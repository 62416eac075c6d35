#include "instrument/mpi_context.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <thread>

namespace vekta::instrument::mpi {
namespace {

bool g_active = false;  // a Session is open (MPI initialised, not finalised)

/// Between two tests of a pending request: short against a case (seconds to hours), long
/// enough that a waiting rank costs nothing measurable.
void nap() {
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

/// Waits for `request` by testing it between naps (MPI_Wait would spin a core).
void wait(MPI_Request& request) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    nap();
  }
}

// Messages to rank 0 share one tag, so that a rank's messages arrive in the order sent (MPI
// does not overtake within a tag): a report is never received after its rank's "done".
constexpr int kToRoot = 1, kAnswer = 2;
enum Kind : std::uint64_t { ask = 0, finished_item = 1, rank_done = 2 };

}  // namespace

bool launched() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr;
}

Session::Session() : uncaught_(std::uncaught_exceptions()) {
  if (g_active) throw std::logic_error("MPI session opened twice");
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  g_active = true;
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    g_active = false;
    throw std::runtime_error("this MPI library does not support MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  if (std::uncaught_exceptions() > uncaught_) return;  // abort_if_active() ends the job
  MPI_Finalize();
  g_active = false;
}

void Session::barrier() const {
  MPI_Request r;
  MPI_Ibarrier(MPI_COMM_WORLD, &r);
  wait(r);
}

std::vector<std::string> Session::all_gather(const std::string& bytes) const {
  const int n = static_cast<int>(bytes.size());
  std::vector<int> sizes(static_cast<size_t>(size_)), offsets(static_cast<size_t>(size_));
  MPI_Request r;
  MPI_Iallgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD, &r);
  wait(r);
  int total = 0;
  for (size_t k = 0; k < sizes.size(); ++k) {
    offsets[k] = total;
    total += sizes[k];
  }
  std::string all(static_cast<size_t>(total), '\0');
  MPI_Iallgatherv(bytes.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR,
                  MPI_COMM_WORLD, &r);
  wait(r);
  std::vector<std::string> out;
  for (size_t k = 0; k < sizes.size(); ++k)
    out.push_back(all.substr(static_cast<size_t>(offsets[k]), static_cast<size_t>(sizes[k])));
  return out;
}

int Session::abort_if_active(int code) {
  if (g_active) MPI_Abort(MPI_COMM_WORLD, code);
  return code;
}

Dealer::Dealer(const Session& session, std::size_t count) : session_(session), count_(count) {}

std::size_t Dealer::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (session_.rank() == 0) return dealt_ < count_ ? dealt_++ : count_;
  ++asking_;  // serve() asks rank 0 on this thread's behalf
  answered_.wait(lock, [&] { return !answers_.empty(); });
  const std::size_t k = answers_.front();
  answers_.pop_front();
  return k;
}

void Dealer::report(std::size_t k) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (session_.rank() == 0)
    reported_.push_back(k);
  else
    outbox_.push_back(k);
}

std::vector<std::size_t> Dealer::reported() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return reported_;
}

void Dealer::serve(const std::function<bool()>& done, const std::function<void()>& poll) {
  // Every message is two 64-bit words (kind, value): sent eagerly, so MPI_Send returns at once.
  auto send = [](Kind kind, std::uint64_t value, int to, int tag) {
    const std::uint64_t m[2] = {kind, value};
    MPI_Send(m, 2, MPI_UINT64_T, to, tag, MPI_COMM_WORLD);
  };
  if (session_.rank() == 0) {
    int ranks_done = 1;  // this one, once done() holds
    bool here_done = false;
    while (!here_done || ranks_done < session_.size()) {
      bool busy = false;
      for (int flag = 1; flag;) {
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, kToRoot, MPI_COMM_WORLD, &flag, &st);
        if (!flag) break;
        std::uint64_t m[2];
        MPI_Recv(m, 2, MPI_UINT64_T, st.MPI_SOURCE, kToRoot, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);  // arrived
        busy = true;
        if (m[0] == ask) {
          std::uint64_t k;
          {
            const std::lock_guard<std::mutex> lock(mutex_);
            k = dealt_ < count_ ? dealt_++ : count_;
          }
          send(ask, k, st.MPI_SOURCE, kAnswer);
        } else if (m[0] == finished_item) {
          const std::lock_guard<std::mutex> lock(mutex_);
          reported_.push_back(static_cast<std::size_t>(m[1]));
        } else {
          ++ranks_done;
        }
      }
      here_done = here_done || done();
      poll();
      if (!busy) nap();
    }
    return;
  }
  MPI_Request pending = MPI_REQUEST_NULL;  // the answer to this rank's open question
  std::uint64_t answer[2] = {0, 0};
  for (;;) {
    bool busy = false, ask_now = false;
    std::deque<std::size_t> reports;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      reports.swap(outbox_);
      ask_now = asking_ > 0 && pending == MPI_REQUEST_NULL;
    }
    for (std::size_t k : reports) send(finished_item, k, 0, kToRoot);
    if (ask_now) {
      MPI_Irecv(answer, 2, MPI_UINT64_T, 0, kAnswer, MPI_COMM_WORLD, &pending);
      send(ask, 0, 0, kToRoot);
    }
    if (pending != MPI_REQUEST_NULL) {
      int flag = 0;
      MPI_Test(&pending, &flag, MPI_STATUS_IGNORE);  // sets pending to MPI_REQUEST_NULL when done
      if (flag) {
        const std::lock_guard<std::mutex> lock(mutex_);
        answers_.push_back(static_cast<std::size_t>(answer[1]));
        --asking_;
        answered_.notify_all();
        busy = true;
      }
    }
    busy = busy || !reports.empty() || ask_now;
    poll();
    if (pending == MPI_REQUEST_NULL && done()) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        reports.swap(outbox_);  // the last threads' last reports
      }
      for (std::size_t k : reports) send(finished_item, k, 0, kToRoot);
      send(rank_done, 0, 0, kToRoot);
      return;
    }
    if (!busy) nap();
  }
}

}  // namespace vekta::instrument::mpi
