# A project that keeps its own pendulum figures under test: each figure's scene is rendered by
# the installed kyvadlo and compared with its committed reference PNG.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/kyvadlo/prefix
#   cmake --build build && ctest --test-dir build --output-on-failure
cmake_minimum_required(VERSION 3.25)
project(pendulum-figures NONE)

find_package(kyvadlo 0.1 REQUIRED)
enable_testing()

# The phase portrait, strictly: at most 1 level per channel, no pixel over it.
kyvadlo_add_figure_test(figure/phase-portrait
                        SCENE figures/phase-portrait.toml
                        REFERENCE references/phase-portrait.png
                        THRESHOLD 1 MAX_PIXELS 0)
