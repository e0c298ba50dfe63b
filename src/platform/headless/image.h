// Image files the runner writes: PNG (frames) and PFM (float dumps).
#pragma once
#include <string>

// 8-bit RGB, rows top-down. Returns false with `error` set when the file cannot be written.
bool write_png(const std::string& path, int width, int height, const unsigned char* rgb,
               std::string& error);
// Portable float map, 3 channels, rows stored bottom-up as the format requires (the caller
// passes rows in the order given by `rows_bottom_up`).
bool write_pfm(const std::string& path, int width, int height, const float* rgb,
               bool rows_bottom_up, std::string& error);
