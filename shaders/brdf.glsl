// Cook-Torrance pieces shared by the scene and the IBL precalc (thesis 2.1, 3.1).
// Roughness r is the perceptual value stored in the maps. The GGX NDF and its importance
// sampling use alpha = r^2 (the convention of Unreal Engine 4 and learnopengl.com); the
// Schlick-GGX k is taken from r itself: k = (r + 1)^2 / 8 for point lights (2.7), k = r^2 / 2
// for image based lighting (3.5).
const float PI = 3.14159265;

// GGX / Trowbridge-Reitz NDF (2.5).
float ndf_ggx(float nh, float alpha)
{
    float a2 = alpha * alpha;
    float d = nh * nh * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Smith's method with Schlick-GGX for each direction (2.6, 2.8).
float geometry_smith(float nv, float nl, float k)
{
    return nv / (nv * (1.0 - k) + k) * nl / (nl * (1.0 - k) + k);
}

// Fresnel-Schlick (2.9).
vec3 fresnel_schlick(float c, vec3 f0)
{
    return f0 + (1.0 - f0) * pow(clamp(1.0 - c, 0.0, 1.0), 5.0);
}

// An orthonormal frame (t, b, n) around n.
mat3 frame_around(vec3 n)
{
    vec3 t = normalize(cross(abs(n.z) < 0.999 ? vec3(0, 0, 1) : vec3(1, 0, 0), n));
    return mat3(t, cross(n, t), n);
}

// Point i of the n-point Hammersley set: (i / n, radical inverse of i in base 2).
vec2 hammersley(uint i, uint n)
{
    return vec2(float(i) / float(n), float(bitfieldReverse(i)) * 2.3283064e-10);
}

// A half vector drawn from the GGX distribution D(h) (n.h) around n.
vec3 sample_ggx(vec2 xi, mat3 frame, float alpha)
{
    float phi = 2.0 * PI * xi.x;
    float c = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
    // (rounding may take c a hair above 1: sqrt of a negative number is NaN on NVIDIA and AMD)
    float s = sqrt(max(1.0 - c * c, 0.0));
    return frame * vec3(s * cos(phi), s * sin(phi), c);
}

// The direction through texel centre `p` (in [-1, 1]^2, row 0 at p.y = -1) of cube face
// `face` (+x, -x, +y, -y, +z, -z), as GL's cube map addressing defines it.
vec3 cube_direction(int face, vec2 p)
{
    vec3 d = face == 0 ? vec3(1, -p.y, -p.x)
           : face == 1 ? vec3(-1, -p.y, p.x)
           : face == 2 ? vec3(p.x, 1, p.y)
           : face == 3 ? vec3(p.x, -1, -p.y)
           : face == 4 ? vec3(p.x, -p.y, 1)
                       : vec3(-p.x, -p.y, -1);
    return normalize(d);
}
