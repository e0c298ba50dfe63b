#include "platform/headless/image.h"
#include "platform/headless/output_file.h"
#include <png.h>
#include <stdio.h>
#include <string.h>
#include <vector>

bool write_png(const std::string& path, int width, int height, const unsigned char* rgb,
               std::string& error)
{
    // Through output_file.h: no half-written PNG ever has the final name.
    OutputFile out;
    if (!output_begin(path, out, error)) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        output_abandon(out);
        error = path + ": PNG encoding failed";
        return false;
    }
    png_init_io(png, out.file);
    png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y)
        png_write_row(png, (png_const_bytep)(rgb + size_t(y) * width * 3));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return output_commit(out, error);
}

bool write_pfm(const std::string& path, int width, int height, const float* rgb,
               bool rows_bottom_up, std::string& error)
{
    OutputFile out;
    if (!output_begin(path, out, error)) return false;
    // "PF" = colour; a negative scale declares little-endian floats. PFM stores the bottom row
    // first.
    fprintf(out.file, "PF\n%d %d\n-1.0\n", width, height);
    for (int y = 0; y < height; ++y) {
        int row = rows_bottom_up ? y : height - 1 - y;
        fwrite(rgb + size_t(row) * width * 3, sizeof(float), size_t(width) * 3, out.file);
    }
    return output_commit(out, error); // a short write shows as ferror / fclose failing there
}
