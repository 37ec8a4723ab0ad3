# SPDX-License-Identifier: MIT
add_test(NAME package.find_package
  COMMAND ${CMAKE_COMMAND}
    -DCSPACE_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DSCENE=${PROJECT_SOURCE_DIR}/data/env1.scene
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
add_test(NAME package.default_build_type
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/build-type
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build-type.cmake)
