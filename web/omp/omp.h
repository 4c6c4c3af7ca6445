#pragma once
// The serial stand-in for OpenMP in the browser build (cmake/web_dependencies.cmake):
// every parallel region is a team of one thread.
inline int omp_get_max_threads() { return 1; }
inline int omp_get_num_procs() { return 1; }
inline int omp_get_num_threads() { return 1; }
inline int omp_get_thread_num() { return 0; }
