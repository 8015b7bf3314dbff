# ctest driver: bad input makes iwavelet_encoder and iwavelet_decoder fail cleanly: exit status 1, a message
# naming the file, within a few seconds, and no output file. Draco 1.5.5's own reader and encoder crash,
# hang or allocate without bound on most of these (src/draco_iwavelet/mesh/input_check.h says where).
#   cmake -DENCODER=... -DDECODER=... -DOUT=dir -P test_bad_input.cmake
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

set(max_seconds 5)
# Runs `tool` (ENCODER or DECODER) on ${OUT}/${input} writing ${OUT}/${output}, and fails the test unless
# it exits with 1 within max_seconds, prints a message naming the input that matches `pattern` (a
# regular expression, "" for any), and leaves no output (nor its .partial).
function(expect_clean_failure tool input output pattern)
  string(TIMESTAMP start "%s")
  execute_process(COMMAND "${${tool}}" -i "${OUT}/${input}" -o "${OUT}/${output}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 30)
  string(TIMESTAMP end "%s")
  math(EXPR seconds "${end} - ${start}")
  string(REPLACE "\n" " " err_line "${err}")
  if(NOT rc STREQUAL "1")
    message(SEND_ERROR "${tool} on ${input}: exit status '${rc}', not 1 (${seconds} s): ${err_line}")
  elseif(seconds GREATER max_seconds)
    message(SEND_ERROR "${tool} on ${input}: took ${seconds} s (at most ${max_seconds}): ${err_line}")
  elseif(NOT err MATCHES "${input}")
    message(SEND_ERROR "${tool} on ${input}: the message does not name the file: ${err_line}")
  elseif(NOT pattern STREQUAL "" AND NOT err MATCHES "${pattern}")
    message(SEND_ERROR "${tool} on ${input}: the message does not say '${pattern}': ${err_line}")
  elseif(EXISTS "${OUT}/${output}" OR EXISTS "${OUT}/${output}.partial")
    message(SEND_ERROR "${tool} on ${input}: left ${output} behind")
  else()
    message(STATUS "${tool} ${input}: ${err_line}")
  endif()
endfunction()

set(vertex_header "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n")
set(face_header "element face 2\nproperty list uchar int vertex_indices\nend_header\n")
set(vertices "0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
# The four the user found: a face index of -1 (Draco's corner table segfaults), of 2,000,000,000 (minutes,
# then bad_alloc), coordinates of +-3e38 whose range overflows a float (Draco's entropy coder segfaults),
# and a directory (bad_alloc in Draco's file reader).
file(WRITE "${OUT}/minus1.ply" "${vertex_header}${face_header}${vertices}3 0 2 1\n3 0 1 -1\n")
expect_clean_failure(ENCODER minus1.ply minus1.iwv "index (-1|4294967295)")
file(WRITE "${OUT}/big.ply" "${vertex_header}${face_header}${vertices}3 0 2 1\n3 0 1 2000000000\n")
expect_clean_failure(ENCODER big.ply big.iwv "index 2000000000")
file(WRITE "${OUT}/huge.ply" "${vertex_header}${face_header}-3e38 0 0\n3e38 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n")
expect_clean_failure(ENCODER huge.ply huge.iwv "x range")
file(MAKE_DIRECTORY "${OUT}/dir.ply")
expect_clean_failure(ENCODER dir.ply dir.iwv "directory")
expect_clean_failure(DECODER dir.ply dir_decoded.ply "")

# The same indices in a file that repeats a vertex: there Draco's reader itself reads out of bounds.
string(REPLACE "vertex 4" "vertex 5" vertex_header_5 "${vertex_header}")
foreach(index -1 2000000000)
  file(WRITE "${OUT}/repeated${index}.ply"
       "${vertex_header_5}${face_header}${vertices}0 0 1\n3 0 2 1\n3 0 1 ${index}\n")
  expect_clean_failure(ENCODER repeated${index}.ply repeated${index}.iwv "vertex index ${index}")
endforeach()
set(obj_vertices "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 0 1\n")
file(WRITE "${OUT}/repeated.obj" "${obj_vertices}f 1 3 2\nf 1 2 2000000000\n")
expect_clean_failure(ENCODER repeated.obj repeated.iwv "position 2000000000")
file(WRITE "${OUT}/comment.obj" "${obj_vertices}f 1 3 2 # comment\nf 1 2 4\n")
expect_clean_failure(ENCODER comment.obj comment.iwv "text after the indices")
# Counts beyond the file: Draco reserves them while it reads the header (length_error), reads binary data
# past its buffer, or sizes an STL mesh by the count first.
string(REPLACE "vertex 4" "vertex 2000000000" count_header "${vertex_header}")
file(WRITE "${OUT}/count.ply" "${count_header}${face_header}${vertices}")
expect_clean_failure(ENCODER count.ply count.iwv "too many entries")
string(REPLACE "ascii" "binary_little_endian" binary_header "${vertex_header}")
string(REPLACE "vertex 4" "vertex 100000000" binary_header "${binary_header}")
file(WRITE "${OUT}/cut.ply" "${binary_header}${face_header}")
expect_clean_failure(ENCODER cut.ply cut.iwv "binary PLY data ends")
string(REPEAT " " 80 stl_header)
file(WRITE "${OUT}/count.stl" "${stl_header}zzzz")
expect_clean_failure(ENCODER count.stl count_stl.iwv "declares 2054847098 triangles")
# A FIFO: Draco's reader would wait for a writer forever; the decoder would read it to the end.
find_program(MKFIFO mkfifo)
if(MKFIFO)
  execute_process(COMMAND "${MKFIFO}" "${OUT}/fifo.ply" "${OUT}/fifo.iwv")
  expect_clean_failure(ENCODER fifo.ply fifo_encoded.iwv "not a regular file")
  expect_clean_failure(DECODER fifo.iwv fifo_decoded.ply "")
endif()
# A missing input.
expect_clean_failure(ENCODER missing.ply missing.iwv "does not exist")
expect_clean_failure(DECODER missing.iwv missing_decoded.ply "")
