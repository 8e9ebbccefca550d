# Conda / Binder environment for the marching-squares tutorial.
# Keep in sync with pyproject.toml: tests/test_environment.py checks the package set,
# the lower bounds and the Python pin.
name: marching-squares
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - numpy>=1.26
  - scipy>=1.11
  - matplotlib>=3.8
  - pillow>=9
  - jupyterlab>=4.0
  - ipywidgets>=8.1
  - ipykernel>=6.25
  - pytest>=7.4
  - nbval>=0.11
  - hypothesis>=6.90
  - scikit-image>=0.22
  - contourpy>=1.2
  - shapely>=2.1
  - nbformat>=5.9
  - imageio-ffmpeg>=0.4.9
  - playwright>=1.40
  - pip
  - pip:
      - -e .
