# vsclab_choose_python(): sets Python3_EXECUTABLE (cache) to an interpreter that has NumPy, unless
# the user chose one. The first python3 on PATH is taken if it imports numpy; else Debian's
# /usr/bin/python3 if it does (a pyenv shim without NumPy often comes first on PATH). Sets
# vsclab_python_note for the status line.
function(vsclab_choose_python)
  set(vsclab_python_note "" PARENT_SCOPE)
  if(DEFINED Python3_EXECUTABLE)
    return()
  endif()
  find_program(vsclab_path_python3 NAMES python3 NO_CACHE)
  foreach(candidate ${vsclab_path_python3} /usr/bin/python3)
    if(EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "The Python interpreter (with NumPy)")
        if(NOT candidate STREQUAL vsclab_path_python3)
          set(vsclab_python_note "; ${vsclab_path_python3}, first on PATH, has no NumPy"
              PARENT_SCOPE)
        endif()
        return()
      endif()
    endif()
  endforeach()
endfunction()
