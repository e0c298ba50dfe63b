// Threads, as the platform gives them to the synth: CreateThread in the exe
// (src/platform/win32/sound.cpp), std::thread natively (src/platform/native/workers.cpp). The
// core has no thread of its own and includes no OS header; it only starts work and waits.
#pragma once

struct Worker;
typedef void (*WorkerFn)(void* arg);

// Runs fn(arg) on a new thread; null when none could start (the caller then runs it itself).
Worker* worker_start(WorkerFn fn, void* arg);
// Waits up to timeout_ms (< 0: for as long as it takes). True when fn has returned; the worker
// is then gone. False on time-out: it still runs, join it again later.
bool worker_join(Worker* worker, int timeout_ms);
// Processors the machine has (at least 1).
int worker_cpu_count();
