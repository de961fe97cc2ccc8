# The harness, one library per folder, bottom to top. A folder includes only from itself, from the
# folders listed before it here, and from ref/; never from one after it.
#   base    files written atomically, text files read whole
#   case    the scene model and the case-file language: lexer, parser, directives, meshes
#   play    the GL-shaped Context, the reference context and its tiers, backend specs; gl/ real GL
#   worker  one isolated child process per (case, backend): containment, timeouts, serialisation
#   judge   comparison layers, image statistics, deviation lists, verdicts
#   golden  stored oracle outputs per case, and blessing them
#   report  results.json, JUnit, the HTML report
#   run     the runner: discovery, the per-case pipeline, jobs and shards
#   explore random scenes judged as run judges cases; signatures; delta-debugging reduction
add_subdirectory(base)
add_subdirectory(case)
add_subdirectory(play)
add_subdirectory(worker)
add_subdirectory(judge)
add_subdirectory(golden)
add_subdirectory(report)
add_subdirectory(run)
add_subdirectory(explore)
