"""The test configuration lives in the project's ``conftest.py`` (one level up), so that it
applies to every pytest run inside the project, from any directory: pinned kernel
environment, figures written to a temporary folder, PNG outputs compared, the checkout
left unchanged."""
