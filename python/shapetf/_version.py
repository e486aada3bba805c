# The release of the Python module; equal to project(ShapeTF VERSION ...) in CMakeLists.txt
# (tests/python/test_pivy_classes.py checks that they agree).
__version__ = "0.1.0"
