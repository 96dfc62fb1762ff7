# The application layer (ui/app) and its two front ends: the command line (ui/cli) and the editor
# (ui/editor, with its widgets under Xvfb in ui/editor/gui).
signwright_add_test_folders()
