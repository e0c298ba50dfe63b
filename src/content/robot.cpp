// The robot: an L-system (thesis 2.2, 3.6) lists the bodies; each body is a sweep (legs, knees,
// arms, elbows, neck, torso) or a hand-made bevelled block (feet, hands, head, visor, brow,
// shoulders, hips, pelvis, the power unit on the back, knee plates) built around a joint of the
// rig, in bind pose, world space.
#include "content/content.h"
#include "animation/rig.h"
#include <math.h>
#include <string.h>

// ---- L-system ----------------------------------------------------------------------------------
// (strlen is not among what the exe's runtime provides)
static int length_of(const char* s)
{
    int n = 0;
    while (s[n]) ++n;
    return n;
}

int lsystem_expand(const char* axiom, const LRule* rules, int rule_count, int steps, char* out,
                   int capacity)
{
    int length = length_of(axiom);
    if (length >= capacity) return -1;
    memcpy(out, axiom, length + 1);
    char* scratch = new char[capacity];
    for (int step = 0; step < steps && length >= 0; ++step) {
        int n = 0;
        for (int i = 0; i < length && n >= 0; ++i) {
            const char* with = 0;
            for (int r = 0; r < rule_count; ++r)
                if (rules[r].symbol == out[i]) with = rules[r].replacement;
            int add = with ? length_of(with) : 1;
            if (n + add >= capacity) {
                n = -1;
                break;
            }
            if (with)
                memcpy(scratch + n, with, add);
            else
                scratch[n] = out[i];
            n += add;
        }
        length = n;
        if (n >= 0) {
            memcpy(out, scratch, n);
            out[n] = 0;
        }
    }
    delete[] scratch;
    return length;
}

// Robot, Trunk, head (K), Arm, hand (M), finGers, Leg, Foot. Lower case: bodies (parts below).
const char ROBOT_AXIOM[] = "R";
const LRule ROBOT_RULES[] = {
    {'R', "pT[L][|L]"}, {'T', "sc[A][|A]xK"}, {'K', "nhvj"},   {'A', "ouefM"},
    {'M', "wqG"},       {'G', "ggg"},         {'L', "itkzbF"}, {'F', "dy"},
};
const int ROBOT_RULE_COUNT = sizeof ROBOT_RULES / sizeof ROBOT_RULES[0];

// ---- the parts -------------------------------------------------------------------------------
// Left-side geometry in millimetres / centimetres (small integers keep the table small).
// bend: the limb's upper joint when the body lies in a bend region (the upper joint, the
// helper = upper + 1 and the lower joint = upper + 2 share the vertices near the bend).
struct Part {
    char symbol;
    unsigned char kind, joint, material, bend;
    // sweep: points, chamfer %, squash x %, squash z %, x mm, z mm, first ring, ring count
    // block: centre x y z mm, half x y z mm, top x %, top z %, bevel mm, z step per index mm
    short v[10];
};

#define NJ NO_JOINT
// Laid out by hand, a part per line:
// clang-format off
// Proportions for presence: no body is thinner than a quarter of its width (the torso is as
// deep as a man's, the limbs as thick as armour), a power unit on the back, a brow over the
// visor, plates on the knees.
static const Part parts[] = {
    {'p', BODY_BLOCK, J_ROOT, MAT_ROBOT_PAINT, NJ, {0, 970, 0, 170, 95, 135, 85, 90, 28, 0}},
    {'s', BODY_SWEEP, J_SPINE, MAT_ROBOT_METAL, NJ, {12, 35, 115, 95, 0, 0, 0, 6}},
    {'c', BODY_SWEEP, J_CHEST, MAT_ROBOT_PAINT, NJ, {8, 40, 112, 84, 0, 0, 6, 6}},
    {'x', BODY_BLOCK, J_CHEST, MAT_ROBOT_METAL, NJ, {0, 1460, -200, 150, 170, 75, 90, 90, 25, 0}},
    {'n', BODY_SWEEP, J_NECK, MAT_ROBOT_METAL, NJ, {12, 30, 100, 100, 0, 0, 12, 5}},
    {'h', BODY_BLOCK, J_HEAD, MAT_ROBOT_PAINT, NJ, {0, 1905, -5, 115, 95, 130, 82, 80, 30, 0}},
    {'v', BODY_BLOCK, J_HEAD, MAT_ROBOT_EYE, NJ, {0, 1915, 114, 90, 30, 23, 100, 100, 8, 0}},
    {'j', BODY_BLOCK, J_HEAD, MAT_ROBOT_PAINT, NJ, {0, 1965, 110, 100, 26, 38, 100, 100, 10, 0}},
    {'o', BODY_BLOCK, J_SHOULDER_L, MAT_ROBOT_PAINT, NJ, {265, 1690, 0, 95, 60, 95, 85, 85, 22, 0}},
    {'u', BODY_SWEEP, J_SHOULDER_L, MAT_ROBOT_PAINT, J_SHOULDER_L, {12, 35, 100, 100, 260, 0, 17, 4}},
    {'e', BODY_SWEEP, J_ELBOW_HELPER_L, MAT_ROBOT_METAL, J_SHOULDER_L, {12, 30, 100, 100, 260, 0, 21, 5}},
    {'f', BODY_SWEEP, J_ELBOW_L, MAT_ROBOT_PAINT, J_SHOULDER_L, {12, 35, 100, 100, 260, 0, 26, 4}},
    {'w', BODY_BLOCK, J_WRIST_L, MAT_ROBOT_RUBBER, NJ, {260, 995, 0, 30, 62, 50, 100, 100, 8, 0}},
    {'q', BODY_BLOCK, J_WRIST_L, MAT_ROBOT_RUBBER, NJ, {240, 975, 52, 16, 35, 14, 100, 100, 4, 0}},
    {'g', BODY_BLOCK, J_WRIST_L, MAT_ROBOT_RUBBER, NJ, {260, 895, -30, 18, 40, 12, 100, 100, 4, 30}},
    {'i', BODY_BLOCK, J_HIP_L, MAT_ROBOT_METAL, NJ, {120, 930, 0, 80, 60, 80, 100, 100, 28, 0}},
    {'t', BODY_SWEEP, J_HIP_L, MAT_ROBOT_PAINT, J_HIP_L, {12, 35, 100, 100, 120, 0, 30, 4}},
    {'k', BODY_SWEEP, J_KNEE_HELPER_L, MAT_ROBOT_METAL, J_HIP_L, {12, 30, 100, 100, 120, 0, 34, 5}},
    {'z', BODY_BLOCK, J_KNEE_L, MAT_ROBOT_PAINT, NJ, {120, 540, 95, 62, 70, 28, 90, 100, 12, 0}},
    {'b', BODY_SWEEP, J_KNEE_L, MAT_ROBOT_PAINT, J_HIP_L, {12, 35, 100, 100, 120, 0, 39, 5}},
    {'d', BODY_BLOCK, J_ANKLE_L, MAT_ROBOT_PAINT, NJ, {120, 60, 45, 78, 60, 130, 85, 75, 18, 0}},
    {'y', BODY_BLOCK, J_ANKLE_L, MAT_ROBOT_RUBBER, NJ, {120, 32, 190, 72, 32, 35, 100, 100, 10, 0}},
};
// clang-format on
#undef NJ
static const int PART_COUNT = sizeof parts / sizeof parts[0];

// Sweep profiles: {height cm, radius mm}. Open ends taper into the neighbouring body.
static const unsigned char rings[][2] = {
    {104, 100}, {109, 112}, {114, 100}, {119, 112}, {124, 100}, {130, 108}, // s: bellows waist
    {128, 150}, {134, 190}, {146, 215}, {162, 215}, {168, 190}, {173, 70},  // c: chest
    {169, 40},  {173, 50},  {177, 44},  {181, 50},  {185, 40},              // n: neck
    {137, 52},  {140, 62},  {158, 66},  {164, 60},                          // u: upper arm
    {129, 45},  {131, 62},  {135, 68},  {139, 62},  {141, 45},              // e: elbow
    {107, 42},  {111, 60},  {126, 66},  {133, 52},                          // f: forearm
    {57, 62},   {62, 86},   {82, 96},   {90, 86},                           // t: thigh
    {46, 58},   {49, 84},   {53, 92},   {57, 84},   {60, 58},               // k: knee
    {12, 52},   {16, 80},   {38, 92},   {48, 80},   {51, 62},               // b: shin
};

int lsystem_bodies(const char* s, Body* out, int capacity)
{
    struct State {
        unsigned char right;
        char last;
        unsigned char count;
    } stack[16], st = {0, 0, 0};
    int depth = 0, n = 0;
    for (; *s; ++s) {
        char c = *s;
        if (c == '[') {
            if (depth < 16) stack[depth++] = st;
            st.last = 0;
        } else if (c == ']') {
            if (depth) st = stack[--depth];
        } else if (c == '|')
            st.right ^= 1;
        else
            for (int p = 0; p < PART_COUNT; ++p)
                if (parts[p].symbol == c) {
                    st.count = st.last == c ? st.count + 1 : 0;
                    st.last = c;
                    if (n >= capacity) return n;
                    Body& b = out[n++];
                    b.part = (unsigned char)p;
                    b.kind = parts[p].kind;
                    int j = parts[p].joint;
                    if (st.right) j = rig_side(j, 1);
                    b.joint = (unsigned char)j;
                    b.right = st.right;
                    b.index = st.count;
                }
    }
    return n;
}

// Up to three joints; the weights are normalised here so that they always sum to one.
static void skin(Vertex& v, const int* ids, const float* w)
{
    float sum = w[0] + w[1] + w[2];
    for (int k = 0; k < 3; ++k) {
        v.joints[k] = (unsigned char)(w[k] > 0 ? ids[k] : ids[0]);
        v.weights[k] = w[k] / sum;
    }
}

// Half the height of the bend region around the elbow and knee helpers, metres.
static const float BEND_HALF = 0.07f;

void content_build_robot(Mesh& mesh, int* body_starts)
{
    Joint joints[JOINT_COUNT];
    rig_bind_pose(joints);
    float joint_y[JOINT_COUNT]; // bind pose world heights (rotations are identity)
    for (int j = 0; j < JOINT_COUNT; ++j) {
        joint_y[j] = 0;
        for (int k = j; k >= 0; k = rig_parent(joints, k)) joint_y[j] += joints[k].position.y;
    }

    char symbols[256];
    lsystem_expand(ROBOT_AXIOM, ROBOT_RULES, ROBOT_RULE_COUNT, ROBOT_LSYSTEM_STEPS, symbols,
                   sizeof symbols);
    Body bodies[64];
    int body_count = lsystem_bodies(symbols, bodies, 64);

    for (int bi = 0; bi < body_count; ++bi) {
        const Body& body = bodies[bi];
        const Part& p = parts[body.part];
        const short* v = p.v;
        int first_vertex = mesh.vertex_count, first_index = mesh.index_count;
        if (body_starts) body_starts[bi] = first_vertex;
        if (p.kind == BODY_SWEEP) {
            float heights[8], radii[8];
            for (int r = 0; r < v[7]; ++r) {
                heights[r] = rings[v[6] + r][0] * 0.01f;
                radii[r] = rings[v[6] + r][1] * 0.001f;
            }
            SweepDesc d = {
                v[0],         v[7],         heights,      radii,
                v[1] * 0.01f, v[2] * 0.01f, v[3] * 0.01f, glm::vec3(v[4], 0, v[5]) * 0.001f,
                p.material,   false};
            sweep_generate(mesh, d);
        } else {
            glm::vec3 c = glm::vec3(v[0], v[1], v[2] + v[9] * body.index) * 0.001f;
            content_add_block(mesh, c, glm::vec3(v[3], v[4], v[5]) * 0.001f, v[6] * 0.01f,
                              v[7] * 0.01f, v[8] * 0.001f, ROBOT_STRIPE_U, p.material);
        }
        for (int i = first_vertex; i < mesh.vertex_count; ++i) {
            Vertex& x = mesh.vertices[i];
            int ids[3] = {p.joint, 0, 0};
            float w[3] = {1, 0, 0};
            if (p.bend != NO_JOINT) {
                // Linear blend across upper / helper / lower around the helper's height.
                float t = glm::clamp((x.position.y - joint_y[p.bend + 1]) / BEND_HALF, -1.f, 1.f);
                ids[0] = p.bend, ids[1] = p.bend + 1, ids[2] = p.bend + 2;
                w[0] = glm::max(t, 0.f), w[1] = 1 - fabsf(t), w[2] = glm::max(-t, 0.f);
            }
            if (body.right) {
                for (int k = 0; k < 3; ++k) ids[k] = rig_side(ids[k], 1);
                x.position.x = -x.position.x;
                x.normal.x = -x.normal.x;
                x.tangent.x = -x.tangent.x;
            }
            skin(x, ids, w);
        }
        if (body.right) // mirroring turns the winding inside out
            for (int i = first_index; i < mesh.index_count; i += 3) {
                unsigned t = mesh.indices[i + 1];
                mesh.indices[i + 1] = mesh.indices[i + 2];
                mesh.indices[i + 2] = t;
            }
    }
    if (body_starts) body_starts[body_count] = mesh.vertex_count;
}

int robot_table_bytes()
{
    int rules = 0;
    for (int r = 0; r < ROBOT_RULE_COUNT; ++r) rules += length_of(ROBOT_RULES[r].replacement) + 1;
    return (int)(sizeof parts + sizeof rings + sizeof ROBOT_RULES + sizeof ROBOT_AXIOM) + rules;
}
