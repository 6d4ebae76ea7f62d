# The flight controllers, one library each: the ARC-LMI cascade and the baselines of
# docs/baselines.md.
add_subdirectory(arc_lmi)
add_subdirectory(px4)
add_subdirectory(se3)
add_subdirectory(indi)
