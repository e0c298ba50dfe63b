// Material textures, generated on the CPU. Why not in a shader: the maps are then plain bytes
// that unit tests can measure (periodicity, mortar fraction, reproducibility of the PRNG), the
// result is bit-identical wherever integer code decides the layout (GPU float paths differ per
// driver), and the cost is small: TEXTURE_SIZE^2 = 262,144 texels per layer, all ten layers in
// tens of milliseconds. Each generator fills float planes (albedo in linear colour, metalness,
// roughness, height in [0, 1]); the normal map comes from the float height (thesis 3.2), so
// it does not carry the 8-bit steps of the stored height.
#include "content/content.h"
#include "content/lights.h"
#include <math.h>
#include <string.h>

#define N TEXTURE_SIZE

namespace {

struct Planes {
    float* r;
    float* g;
    float* b;
    float* metal;
    float* rough;
    float* height;
};

inline int wrap(int i) { return i & (N - 1); }

inline float smooth01(float t)
{
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return t * t * (3 - 2 * t);
}

// Periodic value noise: lattice of `period` cells across the texture (a power of two), so every
// material tiles. u, v in texels.
float lattice(int x, int y, int period, unsigned seed)
{
    x &= period - 1, y &= period - 1;
    return hash_u32(hash_u32(x + seed * 0x9E3779B9U) + y) * (1.0f / 4294967296.0f);
}

float value_noise(float u, float v, int period, unsigned seed)
{
    float fx = u * period / N, fy = v * period / N;
    int ix = (int)floorf(fx), iy = (int)floorf(fy);
    float tx = smooth01(fx - ix), ty = smooth01(fy - iy);
    float a = lattice(ix, iy, period, seed), b = lattice(ix + 1, iy, period, seed);
    float c = lattice(ix, iy + 1, period, seed), d = lattice(ix + 1, iy + 1, period, seed);
    return a + (b - a) * tx + (c - a) * ty + (a - b - c + d) * tx * ty;
}

// Fractal sum of `octaves` octaves starting at `period` cells; result in [0, 1].
float fbm(float u, float v, int period, int octaves, unsigned seed)
{
    float sum = 0, amplitude = 1, total = 0;
    for (int o = 0; o < octaves; ++o) {
        sum += value_noise(u, v, period << o, seed + o) * amplitude;
        total += amplitude;
        amplitude *= 0.5f;
    }
    return sum / total;
}

void set_rgb(Planes& p, int i, float r, float g, float b) { p.r[i] = r, p.g[i] = g, p.b[i] = b; }

// Thin anti-aliased line segments (scratches): `amount` added to the plane along each one.
void scratches(float* plane, Rng& rng, int count, float max_length, float amount, const float* mask)
{
    for (int s = 0; s < count; ++s) {
        float x = rng_float(rng) * N, y = rng_float(rng) * N;
        float angle = rng_float(rng) * 6.2831853f, len = (0.2f + rng_float(rng)) * max_length;
        float dx = cosf(angle), dy = sinf(angle), depth = amount * (0.5f + rng_float(rng));
        for (float t = 0; t < len; t += 0.5f) {
            float px = x + dx * t, py = y + dy * t;
            int ix = (int)floorf(px), iy = (int)floorf(py);
            float fy = py - iy, fx = px - ix;
            // Spread over the two texels across the line.
            bool steep = fabsf(dy) < fabsf(dx);
            float f = steep ? fy : fx;
            int i0 = wrap(iy) * N + wrap(ix);
            int i1 = steep ? wrap(iy + 1) * N + wrap(ix) : wrap(iy) * N + wrap(ix + 1);
            float w0 = 0.5f * (1 - f), w1 = 0.5f * f;
            if (mask) w0 *= mask[i0], w1 *= mask[i1];
            plane[i0] += depth * w0;
            plane[i1] += depth * w1;
        }
    }
}

// ---- floor and ceiling: diamond tread plate (thesis 3.5, fig. 3.4) ------------------------------
// One lens-shaped bump per TREAD_PERIOD cell along the cell's diagonal; odd rows of cells are
// mirrored in x, so the lenses alternate direction row by row.
float tread_lens(int x, int y)
{
    const int P = TREAD_PERIOD;
    int cy = y / P;
    int lx = x % P, ly = y - cy * P;
    if (cy & 1) lx = P - 1 - lx; // mirrored on alternate rows
    float fx = (lx + 0.5f) / P - 0.5f, fy = (ly + 0.5f) / P - 0.5f;
    float a = (fx + fy) * 0.70710678f, b = (fx - fy) * 0.70710678f; // along / across the lens
    const float L = 0.42f, W = 0.1f;
    float along = a / L;
    if (along * along >= 1) return 0;
    float width = W * (1 - along * along); // lens: two circular-ish arcs meeting at the tips
    float d = width - fabsf(b);            // distance inside the lens edge
    if (d <= 0) return 0;
    float edge = smooth01(d / 0.03f);
    return edge * (0.8f + 0.2f * (1 - along * along));
}

void gen_tread(Planes& p)
{
    Rng rng;
    rng_seed(rng, 11);
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x;
            float h = tread_lens(x, y);
            p.height[i] = h;
            // Grime settles in patches and between the bumps, and is no metal: dark, rough,
            // diffuse (it is where the lamps' shadows read). The bare steel between has a steel's
            // reflectance (F0 about 0.6) and a fairly fine polish; the bumps' tops, polished by
            // feet, are the finest. So the floor reads as metal: sharp-ish reflections with dark
            // grime between, not a uniform frosted sheen.
            float patches = smooth01((fbm(x, y, 2, 6, 21) - 0.45f) * 4);
            float dirt = patches * (1 - 0.8f * h);
            float grain = fbm(x, y, 64, 2, 22);
            float steel = 0.56f + 0.1f * grain, grime = 0.07f + 0.05f * grain;
            float base = steel + (grime - steel) * dirt;
            set_rgb(p, i, base, base * 0.98f, base * (1.02f - 0.1f * dirt));
            p.metal[i] = 0.95f - 0.9f * dirt;
            p.rough[i] = 0.3f + 0.12f * grain + 0.45f * dirt - 0.12f * h;
        }
    scratches(p.rough, rng, 150, 80, -0.25f, 0);
}

// ---- walls: bricks (thesis 3.5, fig. 3.8) -------------------------------------------------------
// BRICK_WIDTH x BRICK_HEIGHT cells, odd rows shifted by half a brick; the brick is raised above
// the mortar through the height; PRNG pits on its face; a colour per brick.
const int MORTAR = 2; // half the mortar joint, texels

void gen_brick(Planes& p)
{
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x;
            int row = y / BRICK_HEIGHT;
            int sx = x + ((row & 1) ? BRICK_WIDTH / 2 : 0);
            int col = (sx / BRICK_WIDTH) % (N / BRICK_WIDTH);
            int lx = sx % BRICK_WIDTH, ly = y % BRICK_HEIGHT;
            // Distance to the brick's edge, in texels (measured from texel centres).
            float ex = glm::min(lx + 0.5f, BRICK_WIDTH - lx - 0.5f);
            float ey = glm::min(ly + 0.5f, BRICK_HEIGHT - ly - 0.5f);
            float e = glm::min(ex, ey) - MORTAR;
            float brick = smooth01(e / 2.5f); // bevelled brick edge
            float n = fbm(x, y, 32, 3, 31);
            unsigned id = hash_u32(row * 64 + col + 977);
            float tint = 0.75f + 0.45f * ((id & 255) / 255.0f);
            float hue = ((id >> 8) & 255) / 255.0f - 0.5f;
            float mortar = 0.42f + 0.1f * n;
            float br = (0.42f + 0.06f * hue) * tint * (0.8f + 0.4f * n);
            float bg = (0.15f + 0.03f * hue) * tint * (0.8f + 0.4f * n);
            float bb = 0.09f * tint * (0.8f + 0.4f * n);
            set_rgb(p, i, mortar + (br - mortar) * brick,
                    mortar * 0.97f + (bg - mortar * 0.97f) * brick,
                    mortar * 0.92f + (bb - mortar * 0.92f) * brick);
            p.height[i] = brick * (0.85f + 0.15f * n);
            p.metal[i] = 0.02f;
            p.rough[i] = 0.88f + 0.08f * n;
        }
    // Pits: small round dents on brick faces only (the mortar is already low).
    Rng rng;
    rng_seed(rng, 12);
    for (int k = 0; k < 2200; ++k) {
        int cx = rng_next(rng) & (N - 1), cy = rng_next(rng) & (N - 1);
        float radius = 0.8f + 2.2f * rng_float(rng), depth = 0.15f + 0.35f * rng_float(rng);
        int r = (int)radius + 1;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                float d2 = (dx * dx + dy * dy) / (radius * radius);
                if (d2 >= 1) continue;
                int i = wrap(cy + dy) * N + wrap(cx + dx);
                if (p.height[i] < 0.5f) continue;
                float dent = depth * (1 - d2);
                p.height[i] -= dent;
                p.r[i] *= 1 - 0.5f * dent, p.g[i] *= 1 - 0.5f * dent, p.b[i] *= 1 - 0.5f * dent;
            }
    }
}

// ---- robot: no normal map; the stripe u >= ROBOT_STRIPE_U holds the chamfer ----------------------
// Every face of a robot body maps the whole texture once (main faces u in [0, stripe), chamfers
// the stripe), v running up the face: so the face's edges are where u or v near its ends, the
// bottom where v is low. Paint chips there to bare steel (a rim of dark primer around each chip)
// and on the chamfers, which are mostly worn to bright metal that catches the light; grime
// settles low on a face and runs down it in streaks.
struct RobotLook {
    float r, g, b, metal, rough;      // main faces
    float er, eg, eb, emetal, erough; // what wear lays bare (and the chamfers)
    float wear, grime;                // how much of each
};
const RobotLook robot_looks[3] = {
    {0.80f, 0.35f, 0.045f, 0.0f, 0.42f, 0.62f, 0.61f, 0.60f, 1.0f, 0.26f, 1.0f,
     1.0f},                                                                          // paint, steel
    {0.82f, 0.83f, 0.85f, 1.0f, 0.2f, 0.95f, 0.70f, 0.32f, 1.0f, 0.24f, 0.6f, 0.6f}, // steel, brass
    {0.045f, 0.045f, 0.05f, 0.0f, 0.85f, 0.2f, 0.2f, 0.21f, 0.0f, 0.55f, 0.3f,
     -0.6f}, // rubber, dust
};

void gen_robot(Planes& p, int look)
{
    const RobotLook& l = robot_looks[look];
    const float stripe = ROBOT_STRIPE_U;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x;
            float u = (x + 0.5f) / N, v = (y + 0.5f) / N;
            bool chamfer = u >= stripe;
            float fu = chamfer ? (u - stripe) / (1 - stripe) : u / stripe;
            float edge = glm::min(glm::min(fu, 1 - fu), glm::min(v, 1 - v));
            if (chamfer) edge = 0;
            float chips = fbm(x, y, 32, 3, 40 + look), fine = fbm(x, y, 64, 2, 44 + look);
            // Streaks down the face: noise stretched along v.
            float streak = value_noise(x, y * 0.125f, 64, 48 + look);
            // Worn where chips meet an edge, rarely inside a face, mostly on a chamfer.
            float near_edge = 1 - smooth01(edge / 0.05f);
            float reach = chamfer ? 0.4f : 0.2f * near_edge;
            float bare = l.wear * smooth01((chips - 0.72f + reach) / 0.02f);
            float primer = l.wear * smooth01((chips - 0.70f + reach) / 0.02f) - bare;
            float grime =
                l.grime * glm::clamp(0.3f * (1 - v) * (1 - v) +
                                         0.22f * smooth01((streak - 0.55f) / 0.3f) * (1.1f - v),
                                     -1.f, 1.f);
            float shade = 0.9f + 0.2f * fine;
            glm::vec3 paint = glm::vec3(l.r, l.g, l.b) * shade;
            glm::vec3 metal = glm::vec3(l.er, l.eg, l.eb) * (0.92f + 0.16f * fine);
            glm::vec3 c = glm::mix(paint, glm::vec3(0.3f, 0.1f, 0.05f), primer * 0.6f);
            c = glm::mix(c, metal, bare);
            // Grime darkens (dust on rubber, negative grime, lightens).
            c = grime > 0 ? c * (1 - 0.6f * grime)
                          : glm::mix(c, glm::vec3(0.16f, 0.15f, 0.14f), -grime);
            set_rgb(p, i, c.r, c.g, c.b);
            p.metal[i] = glm::mix(l.metal, l.emetal, bare) * (1 - 0.5f * fabsf(grime));
            p.rough[i] =
                glm::mix(l.rough, l.erough, bare) * (0.9f + 0.2f * fine) + 0.3f * fabsf(grime);
            p.height[i] = 0.5f;
        }
    Rng rng;
    rng_seed(rng, 80 + look);
    scratches(p.rough, rng, 90, 40, -0.2f, 0);
}

// The visor: dark glass, a lit strip across the middle where the optics are, scan rows across
// it; a dark metal rim on its bevels.
void gen_visor(Planes& p)
{
    const float stripe = ROBOT_STRIPE_U;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x;
            float u = (x + 0.5f) / N, v = (y + 0.5f) / N;
            if (u >= stripe) { // the rim
                set_rgb(p, i, 0.06f, 0.06f, 0.065f);
                p.metal[i] = 0.9f, p.rough[i] = 0.3f, p.height[i] = 0.5f;
                continue;
            }
            float fu = u / stripe;
            float across = 1 - smooth01((fabsf(v - 0.5f) - 0.1f) / 0.05f);
            float along = smooth01(fu / 0.08f) * smooth01((1 - fu) / 0.08f);
            float rows = 0.75f + 0.25f * (((y >> 2) & 1) ? 1.f : 0.f);
            float lit = across * along * rows * (0.8f + 0.2f * fbm(x, y, 8, 2, 90));
            set_rgb(p, i, 0.012f + 0.3f * lit, 0.025f + 0.93f * lit, 0.03f + 0.97f * lit);
            p.metal[i] = 0;
            p.rough[i] = 0.05f + 0.15f * lit;
            p.height[i] = 0.5f;
        }
}

// ---- crates: painted steel, raised border and X brace, edges worn to bare metal ---------------
void gen_crate(Planes& p)
{
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x;
            float fx = (x + 0.5f) / N, fy = (y + 0.5f) / N;
            float border = glm::min(glm::min(fx, 1 - fx), glm::min(fy, 1 - fy));
            float diag = glm::min(fabsf(fx - fy), fabsf(fx + fy - 1)) * 0.70710678f;
            float frame = smooth01((0.085f - border) / 0.01f);
            float brace = smooth01((0.04f - diag) / 0.01f);
            float h = glm::max(frame, brace);
            float n = fbm(x, y, 16, 4, 51);
            // Paint wears where raised parts meet use, decided by noise.
            float worn = smooth01((n - 0.62f) * 8) * h + smooth01((n - 0.8f) * 8);
            float g = 0.9f + 0.2f * fbm(x, y, 64, 2, 52);
            set_rgb(p, i, glm::mix(0.16f * g, 0.55f, worn), glm::mix(0.22f * g, 0.55f, worn),
                    glm::mix(0.10f * g, 0.56f, worn));
            p.metal[i] = glm::mix(0.0f, 0.95f, worn);
            p.rough[i] = glm::mix(0.55f + 0.15f * n, 0.3f, worn);
            p.height[i] = h * 0.9f + 0.1f * n;
        }
    Rng rng;
    rng_seed(rng, 13);
    scratches(p.rough, rng, 120, 60, -0.3f, 0);
}

// ---- pipes: red-brown paint with rust patches; weld seams across v -----------------------------
void gen_pipe(Planes& p)
{
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x;
            float n = fbm(x, y, 8, 5, 61);
            float rust = smooth01((n - 0.55f) * 6);
            float seam = smooth01(1 - fabsf(((y + N / 4) & (N / 2 - 1)) - N / 4.0f + 0.5f) / 3);
            set_rgb(p, i, glm::mix(0.30f, 0.36f, rust), glm::mix(0.07f, 0.17f, rust),
                    glm::mix(0.05f, 0.06f, rust));
            p.metal[i] = glm::mix(0.3f, 0.0f, rust);
            p.rough[i] = glm::mix(0.45f, 0.92f, rust);
            p.height[i] = 0.5f + 0.3f * seam + 0.15f * rust * fbm(x, y, 64, 2, 62);
        }
}

// ---- the doorway frame: diagonal hazard stripes, rivets along the edges -----------------------
void gen_frame(Planes& p)
{
    const int rivet = N / 8;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x;
            float stripe =
                smooth01(fabsf((float)((x + y) & (N / 4 - 1)) - N / 8.0f) - N / 16.0f + 1);
            float n = fbm(x, y, 16, 4, 71);
            float worn = smooth01((n - 0.68f) * 8);
            float yr = 0.85f, yg = 0.62f, yb = 0.03f;
            float r = glm::mix(yr, 0.03f, stripe), g = glm::mix(yg, 0.03f, stripe),
                  b = glm::mix(yb, 0.03f, stripe);
            set_rgb(p, i, glm::mix(r, 0.5f, worn), glm::mix(g, 0.5f, worn),
                    glm::mix(b, 0.5f, worn));
            p.metal[i] = worn;
            p.rough[i] = glm::mix(0.5f, 0.35f, worn);
            // Rivets: domes in two columns near the edges (u), every `rivet` texels along v.
            float dx = glm::min(fabsf(x + 0.5f - N * 0.08f), fabsf(x + 0.5f - N * 0.92f));
            float dy = fabsf((float)(y % rivet) + 0.5f - rivet / 2);
            float d2 = (dx * dx + dy * dy) / (9.0f * 9.0f);
            p.height[i] = 0.3f + (d2 < 1 ? 0.7f * sqrtf(1 - d2) : 0) + 0.05f * n;
        }
}

// ---- light fittings: a bright diffuser with a thin dark rim -----------------------------------
void gen_lamp(Planes& p)
{
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x;
            float fx = (x + 0.5f) / N, fy = (y + 0.5f) / N;
            float border = glm::min(glm::min(fx, 1 - fx), glm::min(fy, 1 - fy));
            float rim = smooth01((0.06f - border) / 0.01f);
            float c = glm::mix(LAMP_DIFFUSER_ALBEDO, 0.05f, rim); // (its glow: content/lights.h)
            set_rgb(p, i, c, c * 0.97f, c * 0.9f);
            p.metal[i] = rim * 0.8f;
            p.rough[i] = 0.25f;
            p.height[i] = 0.5f + 0.3f * rim;
        }
}

// Normal strength per material (height 1.0 in texel widths); 0 = flat normal layer.
const unsigned char normal_strength[MATERIAL_COUNT] = {5, 3, 0, 0, 0, 0, 4, 2, 2, 2};

unsigned char to_byte(float v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    return (unsigned char)(v * 255.0f + 0.5f);
}

} // namespace

glm::vec3 height_to_normal(const float* height, int size, int x, int y, float strength)
{
    int m = size - 1; // size is a power of two
    float right = height[y * size + ((x + 1) & m)], left = height[y * size + ((x - 1) & m)];
    float up = height[((y + 1) & m) * size + x], down = height[((y - 1) & m) * size + x];
    glm::vec3 a(2, 0, (right - left) * strength), b(0, 2, (up - down) * strength);
    return glm::normalize(glm::cross(a, b));
}

void height_to_normal_map(const float* height, int size, float strength, unsigned char* normal)
{
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec3 n =
                strength > 0 ? height_to_normal(height, size, x, y, strength) : glm::vec3(0, 0, 1);
            unsigned char* o = normal + 4 * (y * size + x);
            for (int k = 0; k < 3; ++k) o[k] = to_byte(n[k] * 0.5f + 0.5f);
            o[3] = 255;
        }
}

void content_generate_texture(int material, unsigned char* albedo, unsigned char* surface,
                              unsigned char* normal)
{
    float* mem = new float[6 * N * N];
    Planes p = {
        mem, mem + N * N, mem + 2 * N * N, mem + 3 * N * N, mem + 4 * N * N, mem + 5 * N * N};
    switch (material) {
    case MAT_TREAD_PLATE: gen_tread(p); break;
    case MAT_BRICK: gen_brick(p); break;
    case MAT_ROBOT_PAINT: gen_robot(p, 0); break;
    case MAT_ROBOT_METAL: gen_robot(p, 1); break;
    case MAT_ROBOT_RUBBER: gen_robot(p, 2); break;
    case MAT_ROBOT_EYE: gen_visor(p); break;
    case MAT_CRATE: gen_crate(p); break;
    case MAT_PIPE: gen_pipe(p); break;
    case MAT_FRAME: gen_frame(p); break;
    default: gen_lamp(p); break;
    }
    for (int i = 0; i < N * N; ++i) {
        unsigned char* a = albedo + 4 * i;
        // sRGB-encode (gamma 2.2 approximation; the texture is uploaded as sRGB). glm::pow, not
        // powf: MinGW's math.h inlines powf into the double pow, which the exe does not have.
        a[0] = to_byte(glm::pow(glm::clamp(p.r[i], 0.f, 1.f), 1 / 2.2f));
        a[1] = to_byte(glm::pow(glm::clamp(p.g[i], 0.f, 1.f), 1 / 2.2f));
        a[2] = to_byte(glm::pow(glm::clamp(p.b[i], 0.f, 1.f), 1 / 2.2f));
        unsigned char* s = surface + 4 * i;
        s[0] = to_byte(p.metal[i]);
        s[1] = to_byte(glm::clamp(p.rough[i], 0.04f, 1.f));
        s[2] = to_byte(p.height[i]);
        s[3] = 255;
        a[3] = s[0];
    }
    height_to_normal_map(p.height, N, normal_strength[material], normal);
    for (int i = 0; i < N * N; ++i) normal[4 * i + 3] = surface[4 * i + 1];
    delete[] mem;
}

int texture_table_bytes() { return (int)(sizeof robot_looks + sizeof normal_strength); }
