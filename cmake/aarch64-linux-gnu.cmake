# Cross-compiling for 64-bit ARM with Debian's g++-aarch64-linux-gnu
# (scripts/check-aarch64.sh); the kernels build for the neon target.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)
