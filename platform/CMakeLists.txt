# platform: OS adapters implementing core/include/chromocap/io.h
