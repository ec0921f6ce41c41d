"""Shared fixtures: a headless matplotlib reset around every test, the built book, tiers.

Three Hypothesis profiles: ``default`` (200 random examples), ``ci`` (the same 200
examples on every run, derandomized: ``make test``, so that CI runs what ran here) and
``fast`` (25 random examples, ``make check``, which keeps exploring new cases). A test
that needs the built book (the ``book`` fixture) is marked ``slow`` and put in the xdist
group ``book``, so that with ``-n 2 --dist loadgroup`` one worker builds the book once
and runs all of them.
"""

from __future__ import annotations

import os
import re

os.environ.setdefault("MPLBACKEND", "Agg")

import pytest
from _book import BookBuild, build_book
from hypothesis import HealthCheck, settings

settings.register_profile(
    "default",
    deadline=None,
    max_examples=200,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("ci", parent=settings.get_profile("default"), derandomize=True)
settings.register_profile("fast", parent=settings.get_profile("default"), max_examples=25)
settings.load_profile("default")


@pytest.fixture(autouse=True)
def _reset_matplotlib():
    """Close every figure and restore rcParams after each test (python-control's way)."""
    yield
    import sys

    if "matplotlib" in sys.modules:
        import matplotlib as mpl
        import matplotlib.pyplot as plt

        plt.close("all")
        mpl.rcdefaults()


@pytest.fixture(scope="session")
def book(tmp_path_factory: pytest.TempPathFactory) -> BookBuild:
    """The book built once per session (per xdist worker: see the module docstring)."""
    return build_book(tmp_path_factory.mktemp("book"))


#: The expensive end of the other test files (each case about a second or more: sympy's
#: dsolve and checkodesol, video encoding, all twenty figures), left to ``make test``.
#: Measured with ``--durations=0``; matched against node ids. (An explicit
#: ``@pytest.mark.slow`` in the test file does the same.)
SLOW = re.compile(
    "|".join(
        [
            r"tests/test_figures\.py::test_(embedded_animation_stays_small|animated_figure_builds_with_requested_frames)\b",
            r"tests/test_cli\.py::test_(all_twenty_figures_in_one_command|animate_writes_a_video|only_and_other_formats|module_entry_point_exit_status)\b",
            r"tests/test_paper\.py::test_(fig4_fig6_printed_equations_lack_kx|fig3_5_7_solutions_equal_dsolve|critical_general_solution|underdamped_general_solution_in_m|overdamped_general_solution|fig13_exact_solution|general_solutions_specialise_to_the_figures|underdamped_general_solution_sign_misprint|phase_goes_from_0_to_minus_pi)\b",
            r"tests/test_symbolic\.py::test_(general_solutions_solve_their_case|delta_eps_response_solves_the_equation|general_solution_specialised_matches_dsolve|lambdified_solution_matches_solve_ivp|floats_at_critical_damping_give_the_critical_form|expression_forces|free_and_harmonic_pass_checkodesol|delta_eps_transform_with_symbols_matches_sympy|float_expression_force|matches_dsolve_on_a_forced_case|expression_and_class_forces_agree|inverse_laplace_round_trip|lambdify_refuses_general_solutions|floats_next_to_critical_damping)\b",
            r"tests/test_symbolic\.py::test_bad_forces\[.*no Laplace transform",
            # rendering checks and cross-checks of a second or so each (make test runs them)
            r"tests/test_explore\.py::test_(partly_redrawn_axes_match_a_full_redraw|bad_values_are_refused_by_the_bounds|explore_picks_the_story|slider_range_set_later_moves_the_axes|no_figure_leaks|undamped_resonance_has_no_steady_state|mimebundle_has_the_widget_and_a_png|ipympl_canvas_when_it_is_the_backend|timings_split_compute_and_draw|blitted_update_matches_a_full_redraw|figure_keeps_every_artist_visible)\b",
            r"tests/test_explore\.py::test_every_control_moves_every_panel\b",
            r"tests/test_figures\.py::test_static_figure_builds_with_caption_and_title\b",
            r"tests/test_animation\.py::test_labels_clear_the_controls_band_and_each_other\b",
            # the doctests that render and encode animations or build explorers
            r"pkg/oscillation/(player|explore/.*)\.py::",
            r"tests/test_figures\.py::test_(static_figures_keep_their_text_inside_at_any_font_size|sweep_damping_constants_are_the_papers_rounded_values)\b",
            r"tests/test_plots\.py::test_text_follows_font_size_and_is_not_clipped\b",
            r"tests/test_response\.py::test_breakpoints_find_a_short_burst\b",
            r"tests/test_cli\.py::test_(animate_progress_bar_on_a_terminal_only|plot_formats|plot_kinds_draw_the_system)\b",
            r"tests/test_symbolic\.py::test_(harmonic_phase_matches_dsolve_and_prints_exactly|harmonic_phase_solves_the_equation|a_students_own_t_is_the_time|impulse_at_zero_acts_in_full)\b",
            r"tests/test_book\.py::test_chapter_figure_is_the_papers\b",
            r"tests/test_animation\.py::test_(the_scale_note_sits_under_the_mechanism_clear_of_the_titles|builders_return_their_documented_subclasses|save_shows_a_progress_bar_when_asked|pulse_convergence_tends_to_the_impulse_response)\b",
            r"tests/test_stepinfo\.py::test_python_control_on_a_fine_grid_agrees_within_its_spacing\b",
            r"tests/test_misprints_table\.py::test_every_misprint_names_an_existing_test\b",
            r"tests/test_paper\.py::test_fig4_overdamped_output_corrected\b",
            r"tests/test_superposition\.py::test_response_is_the_real_part_of_z_times_the_carrier\b",
            r"tests/test_superposition_plots\.py::test_beats_sweep_label_and_default_time_axis\b",
            r"tests/test_identify\.py::test_noisy_fit_errors_are_honest\b",
            r"tests/test_symbolic\.py::test_(expression_force_at_undamped_resonance|steady_state_is_a_particular_solution)\b",
            r"tests/test_figures\.py::test_sweeps_run_over_r_005_to_14\b",
            r"tests/test_stepinfo\.py::test_against_mpmath\b",
            r"tests/test_animation\.py::test_(energy_bar_adds_up_to_the_initial_energy|sweeps_and_pulse_blit_equal_redraw|blitted_frames_equal_full_redraw|save_formats|jshtml_fallback_keeps_every_frame_past_the_embed_limit)\b",
        ]
    )
)


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Tests that use the built book: slow, in the xdist group ``book``; SLOW: slow."""
    for item in items:
        if "book" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.slow)
            item.add_marker(pytest.mark.xdist_group("book"))
        elif SLOW.search(item.nodeid):
            item.add_marker(pytest.mark.slow)
