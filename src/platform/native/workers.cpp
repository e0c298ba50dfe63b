// workers.h on Linux, for the runner and the tests: std::thread, and a condition variable for
// the timed wait (std::thread has no timed join).
#include "audio/workers.h"
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

struct Worker {
    std::thread thread;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
};

Worker* worker_start(WorkerFn fn, void* arg)
{
    Worker* worker = new Worker;
    worker->thread = std::thread([worker, fn, arg] {
        fn(arg);
        std::lock_guard<std::mutex> lock(worker->mutex);
        worker->done = true;
        worker->finished.notify_all();
    });
    return worker;
}

bool worker_join(Worker* worker, int timeout_ms)
{
    {
        std::unique_lock<std::mutex> lock(worker->mutex);
        auto done = [worker] { return worker->done; };
        if (timeout_ms < 0)
            worker->finished.wait(lock, done);
        else if (!worker->finished.wait_for(lock, std::chrono::milliseconds(timeout_ms), done))
            return false;
    }
    worker->thread.join();
    delete worker;
    return true;
}

int worker_cpu_count()
{
    unsigned n = std::thread::hardware_concurrency();
    return n ? int(n) : 1;
}
