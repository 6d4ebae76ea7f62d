# Tests of the flight controllers.
add_subdirectory(arc_lmi)
add_subdirectory(px4)
add_subdirectory(se3)
add_subdirectory(indi)
