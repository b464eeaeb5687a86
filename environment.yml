# Conda (conda-forge) environment for lg-avc, the same pinned versions as requirements.txt.
#   conda env create -f environment.yml && conda activate lg-avc
# tests/test_packaging.py checks that every pin below equals the one in requirements.txt.
name: lg-avc
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - control=0.10.2
  - slycot=0.7.1
  - numpy=2.4.6
  - scipy=1.17.1
  - matplotlib=3.11.2
  - sympy=1.14.0
  - ipython=9.19.1
  - ipykernel=7.4.0
  - ipywidgets=8.1.9
  - jupyterlab=4.6.7
  - nbclient=0.11.0
  - nbconvert=7.18.0
  - nbformat=5.11.1
  - nbval=0.11.0
  - pytest=9.2.0
  - pytest-xdist=3.9.0
  - pillow=13.0.0
  - setuptools=80.9.0
  - websocket-client=1.9.2
  - pyzmq=27.3.0
  - jupyter_client=8.10.0
  - playwright=1.65.2
  - jupyter-server-mathjax=0.2.6
  - threadpoolctl=3.8.0
  - pip:
    - -e .
