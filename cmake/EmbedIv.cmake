# Turns one Open Inventor file into a C++ raw string literal (the compiled-in default geometry of
# a dragger). Called at build time: cmake -DINPUT=x.iv -DOUTPUT=x.ivh -P EmbedIv.cmake
file(READ "${INPUT}" content)
string(FIND "${content}" ")shapetf_iv\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )shapetf_iv\"")
endif()
file(WRITE "${OUTPUT}.tmp" "R\"shapetf_iv(${content})shapetf_iv\"\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
