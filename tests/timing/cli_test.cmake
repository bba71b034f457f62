# CLI tests of the timing formats: cmake -DFAPGEN=... -DCASE=... -DDATA=... -DEXAMPLES=...
# -DWORK=... -P cli_test.cmake
#
#   same-<file>      `fapgen synth --lips none` on data/<file> writes the same bytes as on the
#                    example's Audacity labels (vp-speech.txt for formats that end with the last
#                    syllable): the same times. Phone-level formats give the lips more detail
#                    than syllables do; tests/lips compare where their lips close.
#   list-without-pw  the syllable list alone (no --pw) gives the same stream as with the .pw
#   detect-note      the detected format is named on stderr
#   error-<name>     a bad timing: exit status 1 and `FILE:LINE:COL: error: ` on stderr
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/expected ${WORK}/actual)
set(PW ${EXAMPLES}/victoria-peak.pw)

function(synth out_dir)
  execute_process(COMMAND ${FAPGEN} synth ${ARGN} -o ${out_dir}/vp.fap
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  set(rc ${rc} PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_same_stream reference)
  synth(${WORK}/expected --pw ${PW} --timing ${reference} --lips none)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "reference run failed (${rc}): ${err}")
  endif()
  synth(${WORK}/actual ${ARGN} --lips none)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run failed (${rc}): ${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/expected/vp.fap
                          ${WORK}/actual/vp.fap RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "streams differ: ${WORK}/expected/vp.fap ${WORK}/actual/vp.fap")
  endif()
endfunction()

# Writes `content` to WORK/<file>, runs synth with it, and checks the status and the message.
function(expect_error file content located says)
  file(WRITE ${WORK}/${file} "${content}")
  synth(${WORK}/actual --pw ${PW} --timing ${WORK}/${file} ${ARGN})
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "expected exit status 1, got ${rc}: ${err}")
  endif()
  string(FIND "${err}" "${WORK}/${file}:${located}: error: " at)
  string(FIND "${err}" "${says}" said)
  if(at EQUAL -1 OR said EQUAL -1)
    message(FATAL_ERROR "expected ${file}:${located}: error: ...${says}..., got:\n${err}")
  endif()
endfunction()

set(full ${EXAMPLES}/victoria-peak.txt)
set(speech ${DATA}/vp-speech.txt)
set(tg "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1\n<exists>\n1\n\"IntervalTier\"\n\"syl\"\n0\n1\n")
string(REGEX MATCH "^same-(.*)$" same "${CASE}")
if(same)
  set(file ${CMAKE_MATCH_1})
  set(reference ${full})
  if(file STREQUAL "vp.marks" OR file STREQUAL "vp.list")
    set(reference ${speech})
  endif()
  expect_same_stream(${reference} --pw ${PW} --timing ${DATA}/${file})
elseif(CASE STREQUAL "list-without-pw")
  expect_same_stream(${speech} --timing ${DATA}/vp.list)
elseif(CASE STREQUAL "forced-format")
  expect_same_stream(${full} --pw ${PW} --timing ${DATA}/vp.segs --timing-format marytts)
elseif(CASE STREQUAL "tier-option")
  expect_same_stream(${full} --pw ${PW} --timing ${DATA}/vp.TextGrid --tier phones)
elseif(CASE STREQUAL "detect-note")
  synth(${WORK}/actual --pw ${PW} --timing ${DATA}/vp.lab)
  string(FIND "${err}" "note: detected timing format 'htk'" at)
  if(NOT rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "expected a note naming htk, got (${rc}): ${err}")
  endif()
elseif(CASE STREQUAL "error-visemes-only")
  # Viseme codes cannot be grouped into the annotation's syllables: say what is missing.
  expect_error(bad.jsonl "{\"AudioOffset\": 0, \"VisemeId\": 0}\n{\"AudioOffset\": 3000000, \"VisemeId\": 19}\n{\"AudioOffset\": 5000000, \"VisemeId\": 0}\n"
               "1:32" "expected WordBoundary events")
  expect_error(bad.marks "{\"time\":0,\"type\":\"viseme\",\"value\":\"t\"}\n{\"time\":200,\"type\":\"viseme\",\"value\":\"sil\"}\n"
               "1:36" "expected word marks")
elseif(CASE STREQUAL "error-htk-unit")
  expect_error(bad.lab "0 300 sil\n300 510 taai3\n" "2:9" "as milliseconds it would last")
elseif(CASE STREQUAL "error-htk-overlap")
  expect_error(bad.lab "0 3000000 sil\n2000000 5100000 taai3\n" "2:17" "overlapping")
elseif(CASE STREQUAL "error-htk-order")
  expect_error(bad.lab "3000000 5100000 taai3\n0 3000000 sil\n" "2:11" "time order")
elseif(CASE STREQUAL "error-htk-truncated")
  expect_error(bad.lab "0 3000000 sil\n3000000 51" "2:11" "expected a label")
elseif(CASE STREQUAL "error-htk-mismatch")
  file(READ ${DATA}/vp.lab lab)
  string(REPLACE " ping4" " ping3" lab "${lab}")
  expect_error(bad.lab "${lab}" "3:17" "expected the syllable 'ping4'")
elseif(CASE STREQUAL "error-phones-mismatch")
  expect_error(bad.lab "0 3000000 sil\n3000000 4000000 t\n4000000 5100000 aai3\n5100000 6200000 k\n6200000 7400000 ing4\n"
               "4:17" "expected the phones of the syllable 'ping4'")
elseif(CASE STREQUAL "error-textgrid-unit")
  expect_error(bad.TextGrid "${tg}2\n0\n400\n\"taai3\"\n400\n1000\n\"ping4\"\n" "15:1"
               "as milliseconds")
elseif(CASE STREQUAL "error-textgrid-overlap")
  expect_error(bad.TextGrid "${tg}2\n0\n0.5\n\"taai3\"\n0.4\n1\n\"ping4\"\n" "18:1" "overlapping")
elseif(CASE STREQUAL "error-textgrid-truncated")
  expect_error(bad.TextGrid "${tg}3\n0\n0.4\n\"taai3\"\n0.4\n1\n\"ping4\"\n" "18:8"
               "found the end of the file")
elseif(CASE STREQUAL "error-pho-unit")
  expect_error(bad.pho "_ 0.3\nt 0.08\n" "2:1" "as seconds it would last")
elseif(CASE STREQUAL "error-pho-truncated")
  expect_error(bad.pho "_ 300\nt 80 50\n" "2:8" "expected the pitch in Hz")
elseif(CASE STREQUAL "error-festival-order")
  expect_error(bad.segs "#\n0.3 100 pau\n0.2 100 taai3\n" "3:1" "expected end times in order")
elseif(CASE STREQUAL "error-festival-truncated")
  expect_error(bad.segs "separator ;\nnfields 1\n" "2:10" "ends the xlabel header"
               --timing-format festival)
elseif(CASE STREQUAL "error-marytts-unit")
  expect_error(bad.dur "#\n300 125 _\n510 125 taai3\n" "3:9" "as milliseconds")
elseif(CASE STREQUAL "error-flite-order")
  expect_error(bad.psdur "pau:0.3 taai3:0.2\n" "1:15" "expected end times in order")
elseif(CASE STREQUAL "error-polly-unit")
  expect_error(bad.marks "{\"time\":0.3,\"type\":\"word\",\"value\":\"taai3\"}\n" "1:9"
               "Polly writes milliseconds")
elseif(CASE STREQUAL "error-polly-truncated")
  expect_error(bad.marks "{\"time\":300,\"type\":\"word\",\"value\":\"taai3\"}\n{\"time\":400,\"ty"
               "2:16" "found the end of the line")
elseif(CASE STREQUAL "error-azure-viseme")
  expect_error(bad.jsonl "{\"AudioOffset\": 3000000, \"VisemeId\": 22}\n" "1:38"
               "expected \"VisemeId\" as a viseme ID from 0 to 21, found 22")
elseif(CASE STREQUAL "error-azure-order")
  expect_error(bad.jsonl "{\"AudioOffset\": 3000000, \"Duration\": 2100000, \"Text\": \"taai3\"}\n{\"AudioOffset\": 2000000, \"Duration\": 2300000, \"Text\": \"ping4\"}\n"
               "2:1" "expected word events in time order")
elseif(CASE STREQUAL "error-list-unit")
  expect_error(bad.list "taai 0 5 1 3 0 0 0.5 0\n" "1:8" "frames at 25 fps")
elseif(CASE STREQUAL "error-list-truncated")
  expect_error(bad.list "taai 0 210 1 3 0 0 0.5 0\nping 0 230 0 4 0" "2:17" "missing P")
elseif(CASE STREQUAL "error-unknown-format")
  expect_error(bad.txt "hello world\n" "1:1" "expected a timing file in one of the formats")
else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
