// The Win32 side of the music: waveOut (winmm) playback and clock, the synth's worker threads
// on CreateThread (audio/workers.h), and intro-test.exe's /wav.
#include <windows.h>
#include <mmsystem.h>
#include "platform/win32/sound.h"
#include "audio/dsp.h"
#include "audio/soundtrack.h"
#include "audio/workers.h"
#include "core/log.h"

// ---- workers.h: a Worker is the thread's HANDLE -------------------------------------------------
namespace {
struct Start {
    WorkerFn fn;
    void* arg;
};
// The thread entry is stdcall and returns a DWORD; WorkerFn is neither, so a trampoline.
DWORD WINAPI thread_main(void* p)
{
    Start start = *static_cast<Start*>(p);
    delete static_cast<Start*>(p);
    start.fn(start.arg);
    return 0;
}
} // namespace

Worker* worker_start(WorkerFn fn, void* arg)
{
    Start* start = new Start;
    start->fn = fn;
    start->arg = arg;
    HANDLE thread = CreateThread(0, 0, thread_main, start, 0, 0);
    if (!thread) delete start;
    return reinterpret_cast<Worker*>(thread);
}

bool worker_join(Worker* worker, int timeout_ms)
{
    HANDLE thread = reinterpret_cast<HANDLE>(worker);
    if (WaitForSingleObject(thread, timeout_ms < 0 ? INFINITE : DWORD(timeout_ms)) != WAIT_OBJECT_0)
        return false;
    CloseHandle(thread);
    return true;
}

int worker_cpu_count()
{
    SYSTEM_INFO info;
    GetSystemInfo(&info);
    return info.dwNumberOfProcessors ? int(info.dwNumberOfProcessors) : 1;
}

// ---- playback --------------------------------------------------------------------------------
static HWAVEOUT device;
static WAVEHDR buffer;
static bool stalled;

void sound_start()
{
    WAVEFORMATEX format = {WAVE_FORMAT_PCM, 2, SAMPLE_RATE, SAMPLE_RATE * 4, 4, 16, 0};
    if (waveOutOpen(&device, WAVE_MAPPER, &format, 0, 0, CALLBACK_NULL) != MMSYSERR_NOERROR) {
        device = 0; // no audio device: silent, on the wall clock
        log_text("sound: no audio device, the wall clock is the clock\n");
        return;
    }
    log_text("sound: waveOut plays, its position is the clock\n");
    // One buffer holding the whole song: nothing to refill, nothing to drift.
    buffer.lpData = (LPSTR)soundtrack_pcm();
    buffer.dwBufferLength = DWORD(soundtrack_frames()) * 4;
    waveOutPrepareHeader(device, &buffer, sizeof buffer);
    waveOutWrite(device, &buffer, sizeof buffer);
}

float sound_seconds(float wall)
{
    if (!device || stalled) return wall;
    MMTIME time;
    time.wType = TIME_SAMPLES;
    waveOutGetPosition(device, &time, sizeof time);
    // Some drivers answer in bytes whatever was asked.
    float samples = time.wType == TIME_SAMPLES ? float(time.u.sample)
                    : time.wType == TIME_BYTES ? float(time.u.cb / 4)
                                               : -1.f;
    float t = samples / SAMPLE_RATE;
    // A device whose position does not move (a null driver) would freeze the picture: a second
    // behind the wall clock, the wall clock takes over for good.
    if (samples < 0.f || wall - t > 1.f) {
        stalled = true;
        log_text("sound: the device's position stalled, the wall clock takes over\n");
        return wall;
    }
    return t;
}

void sound_stop()
{
    if (device) waveOutReset(device);
}

#if INTRO_CAPTURE
// ---- /wav FILE.wav -------------------------------------------------------------------------------
static double seconds()
{
    LARGE_INTEGER counter, frequency;
    QueryPerformanceCounter(&counter);
    QueryPerformanceFrequency(&frequency);
    return double(counter.QuadPart) / double(frequency.QuadPart);
}

static void put32(unsigned char* p, DWORD v)
{
    for (int i = 0; i < 4; ++i) p[i] = (unsigned char)(v >> (8 * i));
}

void sound_write_wav(const char* path)
{
    double start = seconds();
    soundtrack_start(0);
    soundtrack_wait(-1);
    DWORD ms = DWORD((seconds() - start) * 1000);

    // RIFF/WAVE: the 16-byte PCM fmt chunk, then the data.
    DWORD bytes = DWORD(soundtrack_frames()) * 4;
    unsigned char head[44] = {'R', 'I', 'F', 'F', 0,  0, 0, 0, 'W', 'A', 'V', 'E',
                              'f', 'm', 't', ' ', 16, 0, 0, 0, 1,   0,   2,   0};
    put32(head + 4, 36 + bytes);
    put32(head + 24, SAMPLE_RATE);
    put32(head + 28, SAMPLE_RATE * 4);
    head[32] = 4;
    head[34] = 16;
    head[36] = 'd', head[37] = 'a', head[38] = 't', head[39] = 'a';
    put32(head + 40, bytes);
    HANDLE f = CreateFileA(path, GENERIC_WRITE, 0, 0, CREATE_ALWAYS, FILE_ATTRIBUTE_NORMAL, 0);
    DWORD written = 0;
    if (f == INVALID_HANDLE_VALUE || !WriteFile(f, head, 44, &written, 0) ||
        !WriteFile(f, soundtrack_pcm(), bytes, &written, 0) || written != bytes)
        ExitProcess(1);
    CloseHandle(f);

    // "wav: render N ms" on stdout, for the Wine test's report.
    char text[64] = "wav: render ";
    char* p = text + 12;
    char digits[12];
    int d = 0;
    do digits[d++] = char('0' + ms % 10);
    while (ms /= 10);
    while (d) *p++ = digits[--d];
    const char* rest = " ms\n";
    while (*rest) *p++ = *rest++;
    WriteFile(GetStdHandle(STD_OUTPUT_HANDLE), text, DWORD(p - text), &written, 0);
    ExitProcess(0);
}
#endif
