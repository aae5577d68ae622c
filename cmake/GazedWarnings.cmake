# gazed_warnings(target): warnings on, and errors, for project code only.
# Generated code (protobuf, gRPC, fastddsgen) does not use this.
function(gazed_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference
    $<$<BOOL:${GAZED_WERROR}>:-Werror>)
endfunction()
