# Copyright (c) 2026 The Foliation_quad_meshing authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Runs a program and checks its exit code, its output and the files it writes (ctest's
# PASS_REGULAR_EXPRESSION ignores the exit code).
#   cmake -DPROGRAM=... -DARGS="a|b" (arguments separated by |) -DEXPECT_RC=2 [-DEXPECT_REGEX=...] [-DEXPECT_FILE=...]
#         [-DEXPECT_FILE_REGEX=...] [-DEXPECT_NO_REGEX=...] [-DWORKDIR=...] -P check_run.cmake
# EXPECT_FILE_REGEX: a regular expression the contents of EXPECT_FILE must match.
# EXPECT_NO_REGEX: a regular expression the output must not match.
if(NOT WORKDIR)
  set(WORKDIR ".")
endif()
string(REPLACE "|" ";" ARGS "${ARGS}")
if(EXPECT_FILE)
  file(REMOVE "${WORKDIR}/${EXPECT_FILE}")
endif()
execute_process(COMMAND ${PROGRAM} ${ARGS} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXPECT_RC}")
endif()
if(EXPECT_REGEX AND NOT "${out}${err}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "the output does not match '${EXPECT_REGEX}'")
endif()
if(EXPECT_NO_REGEX AND "${out}${err}" MATCHES "${EXPECT_NO_REGEX}")
  message(FATAL_ERROR "the output matches '${EXPECT_NO_REGEX}'")
endif()
if(EXPECT_FILE AND NOT EXISTS "${WORKDIR}/${EXPECT_FILE}")
  message(FATAL_ERROR "${EXPECT_FILE} was not written")
endif()
if(EXPECT_FILE AND EXPECT_FILE_REGEX)
  file(READ "${WORKDIR}/${EXPECT_FILE}" contents)
  if(NOT "${contents}" MATCHES "${EXPECT_FILE_REGEX}")
    message(FATAL_ERROR "${EXPECT_FILE} does not match '${EXPECT_FILE_REGEX}'")
  endif()
endif()
