# Jupyter Book 1.x configuration (pinned in pyproject's [book] extra). Built from the repo
# root by `make book`: `jupyter-book build . -W -n --keep-going`.
title: Free and forced harmonic oscillations
author: The oscillation project
copyright: "2026"
only_build_toc_files: true
exclude_patterns:
  - .venv
  - .git
  - .ci
  - pkg
  - tests
  - benchmarks
  - _build
  - _vendor
  - notebooks
  - README.md
  - .pytest_cache
  - .hypothesis
  - .ruff_cache
  - "**/.*"
  - "**.ipynb_checkpoints"

execute:
  # Executed at build time: `make book` first runs book/_tools/execute.py, which executes
  # the chapters' notebooks one per core into the jupyter cache in _build/.jupyter_cache;
  # the build reads their outputs from it (and would run a chapter missing from it itself),
  # which also makes a no-change rebuild fast. `make book` clears it when OSC_BOOK_FRESH
  # is set (CI).
  execute_notebooks: cache
  timeout: 300
  allow_errors: false
  raise_on_error: true
  # Anything a chapter writes to stderr (a stray warning) becomes a build warning, and
  # -W turns that into a failure.
  stderr_output: remove-warn

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - substitution
  myst_dmath_double_inline: true

bibtex_bibfiles:
  - references.bib

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  extra_footer: |
    <p>Companion to H. Pleym's paper on free and forced harmonic oscillations.
    The text of this book is licensed under
    <a href="https://creativecommons.org/licenses/by/4.0/">CC BY 4.0</a>;
    the code (the package <code>oscillation</code> and the chapters' code cells)
    under the BSD 3-Clause License (the repository's LICENSE file).</p>

# No launch buttons: the book reads offline, and nothing on a page reaches the network.
launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  thebe: false

latex:
  latex_documents:
    targetname: book.tex

sphinx:
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
  local_extensions:
    # Offline MathJax (when vendored) and the .ipynb download of every chapter.
    offline_book: book/_ext
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    # A widget state would pull require.js and the widget manager from a CDN.
    nb_ipywidgets_js: {}
    numfig: true
    numfig_secnum_depth: 1
    math_numfig: true
    math_eqref_format: "({number})"
    html_show_sourcelink: true
    # The API reference: numpydoc sections as plain text (no cross-references to
    # types such as "number" or "array_like" that have no target).
    autodoc_typehints: none
    autodoc_member_order: bysource
    autodoc_default_options:
      members: true
      undoc-members: false
      no-value: true  # module constants by their doc comment, not their (long) repr
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    napoleon_use_param: false
    napoleon_use_rtype: false
    napoleon_use_ivar: true
    # Nitpicky mode checks every cross-reference. Types named in the docstrings' prose
    # ("list of Artist", "array_like") and names outside the package (numpy, matplotlib,
    # argparse: no intersphinx, the build is offline) have no target here; references
    # to the package's own names ("oscillation.…") stay checked.
    nitpick_ignore_regex:
      - ["py:class", "(?!oscillation\\.).*"]
      - ["py:(exc|func|meth|class|attr)", "(argparse|numpy|np|matplotlib|sympy|control|scipy)\\..*"]
      # short names inside docstrings that Sphinx cannot resolve from their module
      # (nitpick_ignore would need tuples, which YAML cannot write)
      - ["py:meth", "Oscillator\\.response|Force\\.__call__"]
      - ["py:attr", "scale|fps"]
