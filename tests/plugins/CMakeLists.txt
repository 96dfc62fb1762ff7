# The plugins of plugins/: the generated avatar, the OpenGL renderer and the notation systems.
signwright_add_test_folders()
