// nested include; also included directly by include_twice.frag
float sq(float v) { return v * v; }
