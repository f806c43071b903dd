# Writes INPUT as a C array `NAME` (unsigned char) into the header OUTPUT.
# Run as: cmake -DINPUT=... -DOUTPUT=... -DNAME=... -P EmbedFile.cmake
file(READ ${INPUT} hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; do not edit.\n#pragma once\nstatic const unsigned char ${NAME}[] = {${bytes}};\n")
