# Installs the pinned packages of tests/bag/js into DIR with `npm ci`, once per lock file: a
# stamp holding the lock file's hash skips the install when nothing changed.
file(SHA256 "${DIR}/package-lock.json" lock_hash)
set(stamp "${DIR}/node_modules/.usv_lock_sha256")
if(EXISTS "${stamp}")
  file(READ "${stamp}" old_hash)
  if(old_hash STREQUAL lock_hash)
    message(STATUS "npm packages up to date in ${DIR}")
    return()
  endif()
endif()
execute_process(
  COMMAND "${NPM}" ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY "${DIR}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "npm ci failed in ${DIR} (exit ${rc})")
endif()
file(WRITE "${stamp}" "${lock_hash}")
