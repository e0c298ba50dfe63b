// render, bench and info: the runner's everyday commands.
#include "platform/headless/image.h"
#include "platform/headless/runner.h"
#include "animation/story.h"
#include "content/content.h"
#include "gl/gl_util.h"
#include "platform/headless/gl_debug.h"
#include <algorithm>
#include <chrono>
#include <stdio.h>

namespace {

double now_seconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// core/intro.h's PrecalcStage, in order.
const char* const stage_names[] = {"textures",   "meshes",    "animation", "probe",
                                   "irradiance", "prefilter", "brdf_lut",  "scene",
                                   "shadows",    "occlusion", "song"};
static_assert(sizeof stage_names / sizeof *stage_names == STAGE_COUNT, "a name per stage");

struct StageTimer {
    double stage_start[STAGE_COUNT + 1] = {};
    int current = -1;
};

bool time_stage(int stage, float, void* user)
{
    StageTimer& timer = *static_cast<StageTimer*>(user);
    if (stage == timer.current) return true; // progress within a stage
    gl.Finish(); // GL work of the previous stage counts to it, not to the next
    timer.stage_start[stage] = now_seconds();
    timer.current = stage;
    return true;
}

} // namespace

int command_render(int argc, char** argv)
{
    Options options;
    if (!parse_options(argc, argv, 2, "--backend --scene --size --time --out --gl-debug", options))
        return EXIT_USAGE;
    if (!options.positional.empty())
        return usage_error("unexpected argument " + options.positional[0]);
    if (!options.has_size) return usage_error("render needs --size WxH");
    if (options.times.empty()) return usage_error("render needs at least one --time T");
    // One file per instant: two instants that round to the same name would overwrite.
    std::vector<std::string> names;
    for (float time : options.times) {
        char name[256];
        snprintf(name, sizeof name, "/%s_%s_%dx%d_%.3f.png", options.scene->name,
                 backend_name(options.backend), options.width, options.height, time);
        if (std::find(names.begin(), names.end(), name) != names.end())
            return usage_error("two --time values give the same file name " +
                               std::string(name + 1) + " (names keep three decimals)");
        names.push_back(name);
    }
    std::string error;
    if (!ensure_output_dir(options.out, error)) return usage_error(error);
    if (int code = start_session(options, nullptr, nullptr)) return code;
    std::vector<unsigned char> rgb;
    int problems = gl_debug_problems(); // the precalc's own are reported as they come, and count
    if (problems)
        fprintf(stderr,
                "intro-headless: GL errors or performance warnings in the precalc (above)\n");
    for (size_t i = 0; i < options.times.size(); ++i) {
        const std::string& name = names[i];
        float time = options.times[i];
        if (!render_rgb(time, options.width, options.height, rgb)) {
            fprintf(stderr, "intro-headless: out of GL memory rendering %dx%d\n", options.width,
                    options.height);
            return EXIT_FAILED;
        }
        if (!write_png(options.out + name, options.width, options.height, rgb.data(), error)) {
            fprintf(stderr, "intro-headless: %s\n", error.c_str());
            return EXIT_FAILED;
        }
        printf("%s%s\n", options.out.c_str(), name.c_str());
        if (options.gl_debug && gl_debug_problems() > problems) {
            fprintf(stderr, "intro-headless: GL errors or performance warnings at t=%.3f (above)\n",
                    time);
            problems = gl_debug_problems();
        }
    }
    end_session(options);
    if (problems) {
        fprintf(stderr, "intro-headless: %d GL errors or performance warnings (--gl-debug)\n",
                problems);
        return EXIT_FAILED;
    }
    return EXIT_OK;
}

int command_bench(int argc, char** argv)
{
    Options options;
    if (!parse_options(argc, argv, 2, "--backend --scene --size --frames", options))
        return EXIT_USAGE;
    if (!options.positional.empty())
        return usage_error("unexpected argument " + options.positional[0]);
    if (!options.has_size) return usage_error("bench needs --size WxH");
    StageTimer timer;
    double start = now_seconds();
    if (int code = start_session(options, time_stage, &timer)) return code;
    printf("bench: %s back end, scene %s, %dx%d, %d frames\n", backend_name(options.backend),
           options.scene->name, options.width, options.height, options.frames);
    printf("precalc total %.3f s (context and shaders included)\n",
           timer.stage_start[STAGE_COUNT] - start);
    for (int s = 0; s < STAGE_COUNT; ++s)
        printf("  %-11s %9.4f s\n", stage_names[s],
               timer.stage_start[s + 1] - timer.stage_start[s]);

    std::vector<double> ms;
    std::vector<unsigned char> rgb;
    RenderTarget target = gl_render_target(GL_RGBA8, options.width, options.height, false);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    Viewport all = {0, 0, options.width, options.height};
    // The first frame on its own: first-use costs (shader variants, the targets' allocation,
    // the precalc's queued work) land here. The exe pays them in a warm-up frame before its
    // clock starts; the timeline's frames below exclude them.
    double first = now_seconds();
    intro::frame(0, all);
    gl.Finish();
    printf("first frame ms: %.2f (first-use costs; the exe draws it before its clock starts)\n",
           (now_seconds() - first) * 1000);
    for (int i = 0; i < options.frames; ++i) {
        float t = options.frames > 1 ? intro::duration() * i / (options.frames - 1) : 0;
        double t0 = now_seconds();
        intro::frame(t, all);
        gl.Finish();
        ms.push_back((now_seconds() - t0) * 1000);
    }
    std::sort(ms.begin(), ms.end());
    printf("frame ms: min %.2f  median %.2f  max %.2f\n", ms.front(), ms[ms.size() / 2], ms.back());
    end_session(options);
    return EXIT_OK;
}

int command_info(int argc, char** argv)
{
    Options options;
    if (!parse_options(argc, argv, 2, "--backend --scene", options)) return EXIT_USAGE;
    if (!options.positional.empty())
        return usage_error("unexpected argument " + options.positional[0]);
    if (int code = start_session(options, nullptr, nullptr)) return code;
    const intro::Stats& s = intro::stats();
    const ContentInfo content = content_info();
    printf("{\"scene\": \"%s\", \"duration\": %.3f, \"lights\": %d, \"textures\": %d, "
           "\"meshes\": %d, \"triangles\": %d, \"joints\": %d, \"keyframes\": %d, "
           "\"shader_bytes\": %d, \"animation_bytes\": %d, ",
           options.scene->name, intro::duration(), s.lights, s.textures, s.meshes, s.triangles,
           s.joints, s.keyframes, s.shader_bytes, animation_data_bytes());
    printf("\"content\": {\"textures\": %d, \"meshes\": %d, \"bodies\": %d, \"triangles\": %d, "
           "\"joints\": %d, \"lsystem_symbols\": %d, \"generator_bytes\": %d}, ",
           content.textures, content.meshes, content.bodies, content.triangles, content.joints,
           content.lsystem_symbols, content.generator_bytes);
    const StoryBeat* beats = nullptr;
    int beat_count = story_beats(&beats);
    printf("\"beats\": [");
    for (int i = 0; i < beat_count; ++i)
        printf("%s{\"name\": \"%s\", \"time\": %.3f}", i ? ", " : "", beats[i].name, beats[i].time);
    printf("], \"gl_renderer\": \"%s\", \"gl_version\": \"%s\"}\n",
           (const char*)gl.GetString(GL_RENDERER), (const char*)gl.GetString(GL_VERSION));
    end_session(options);
    return EXIT_OK;
}
