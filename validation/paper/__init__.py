"""The figure scripts of the paper (run as scripts: validation/paper/<name>.py). A package so that
a script of validation/ takes their shared runs and readers by name: `from paper import
paper_runs` (validation/coupled_frame_equivalence.py), without a sys.path edit."""
