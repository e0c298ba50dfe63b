#include "platform/headless/image.h"
#include <png.h>
#include <stdio.h>
#include <string.h>
#include <errno.h>
#include <vector>

bool write_png(const std::string& path, int width, int height, const unsigned char* rgb,
               std::string& error)
{
    // Write to a temporary name and rename, so that no half-written PNG has the final name.
    std::string temporary = path + ".part";
    FILE* file = fopen(temporary.c_str(), "wb");
    if (!file) {
        error = path + ": " + strerror(errno);
        return false;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(file);
        remove(temporary.c_str());
        error = path + ": PNG encoding failed";
        return false;
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y) png_write_row(png, (png_const_bytep)(rgb + y * width * 3));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (fclose(file) != 0 || rename(temporary.c_str(), path.c_str()) != 0) {
        error = path + ": " + strerror(errno);
        remove(temporary.c_str());
        return false;
    }
    return true;
}

bool write_pfm(const std::string& path, int width, int height, const float* rgb,
               bool rows_bottom_up, std::string& error)
{
    std::string temporary = path + ".part";
    FILE* file = fopen(temporary.c_str(), "wb");
    if (!file) {
        error = path + ": " + strerror(errno);
        return false;
    }
    // "PF" = colour; a negative scale declares little-endian floats. PFM stores the bottom row
    // first.
    fprintf(file, "PF\n%d %d\n-1.0\n", width, height);
    for (int y = 0; y < height; ++y) {
        int row = rows_bottom_up ? y : height - 1 - y;
        fwrite(rgb + size_t(row) * width * 3, sizeof(float), size_t(width) * 3, file);
    }
    if (fclose(file) != 0 || rename(temporary.c_str(), path.c_str()) != 0) {
        error = path + ": " + strerror(errno);
        remove(temporary.c_str());
        return false;
    }
    return true;
}
