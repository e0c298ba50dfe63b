# cmake -DIN=file -DOUT=header.h -DNAME=symbol -P bin2h.cmake
# Embeds a binary file as a C array (generated into the build tree only).
file(READ "${IN}" hex HEX)
string(LENGTH "${hex}" n)
math(EXPR bytes "${n} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," body "${hex}")
string(REGEX REPLACE "((0x..,){24})" "\\1\n" body "${body}")
file(WRITE "${OUT}.tmp" "/* generated from ${IN} by bin2h.cmake - do not edit */\n#pragma once\nstatic const unsigned char ${NAME}[${bytes}] = {\n${body}\n};\n")
file(RENAME "${OUT}.tmp" "${OUT}")
