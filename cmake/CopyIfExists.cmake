# cmake -DFILE=path -DTO=folder -P CopyIfExists.cmake: copies FILE into TO when it exists.
if(EXISTS "${FILE}")
  file(COPY "${FILE}" DESTINATION "${TO}")
endif()
