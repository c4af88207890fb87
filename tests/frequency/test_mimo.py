"""Multi-input multi-output loops: the generalized Nyquist criterion and loop-at-a-time
margins.  Oracles: the SISO answers channel by channel for diagonal loops, the exact
closed-loop inertia of a state-space realization (Sylvester's identity) against the
transfer-matrix route (McMillan denominator), the certified engine against the exact
count."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.errors import InputError

s = sp.Symbol("s")


@pytest.mark.parametrize("entries", [
    ["4/(s+1)^3", "1/(s+2)"],
    ["2/(s-1)", "1/(s^2 + s + 1)"],
    ["10/((s+1)(s+2))", "3/(s - 2)", "1/(s+5)"],
    ["0.5 (s - 1)/(s + 1)^2", "5/(s^2 + 0.2 s + 1)"],
])
def test_diagonal_loops_are_the_siso_answers(entries):
    n = len(entries)
    rows = "; ".join(", ".join(e if i == j else "0" for j in range(n)) for i, e in
                     enumerate(entries))
    r = symstab.nyquist(rows)
    siso = [symstab.nyquist(e) for e in entries]
    assert r.open_loop_right == sum(x.open_loop_right for x in siso)
    assert r.closed_loop_right == sum(x.closed_loop_right for x in siso)
    assert r.encirclements == sum(x.encirclements for x in siso)
    assert (r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE) == \
        all(x.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE for x in siso)
    for i in range(len(siso)):
        m = symstab.margins(rows, channel=i)
        assert m.gain_margins == pytest.approx(symstab.margins(entries[i]).gain_margins)


def _minimal(A, B, C) -> bool:
    n = A.rows
    ctrb = sp.Matrix.hstack(*[A**k * B for k in range(n)])
    obsv = sp.Matrix.vstack(*[C * A**k for k in range(n)])
    return ctrb.rank() == n and obsv.rank() == n


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 3), st.integers(2, 3), st.data())
def test_transfer_matrix_route_equals_state_space_route(n_states, size, data):
    """Random integer (A, B, C, D), stable or not: Z of the state-space loop (exact
    inertia of A − B(I + D)⁻¹C) = Z of its transfer matrix (McMillan denominator and
    det(I + L)), and the certified engine agrees."""
    n = n_states + size - 1
    ints = st.integers(-3, 3)
    A = sp.Matrix(n, n, data.draw(st.lists(ints, min_size=n * n, max_size=n * n)))
    B = sp.Matrix(n, size, data.draw(st.lists(ints, min_size=n * size, max_size=n * size)))
    C = sp.Matrix(size, n, data.draw(st.lists(ints, min_size=n * size, max_size=n * size)))
    D = sp.zeros(size, size)
    S = symstab.StateSpace(A, B, C, D)
    try:
        r_ss = symstab.nyquist(S)
    except symstab.SymstabError:
        return
    if not _minimal(A, B, C):  # hidden modes: only the state-space route sees them
        return
    L = S.transfer_matrix(s)
    r_tf = symstab.nyquist(L, "s")
    assert r_tf.closed_loop_right == r_ss.closed_loop_right
    assert r_tf.open_loop_right == r_ss.open_loop_right
    if r_ss.encirclements is not None:
        cert = symstab.nyquist(S, method="certified")
        assert cert.closed_loop_right == r_ss.closed_loop_right
        Acl = A - B * C
        eig = np.linalg.eigvals(np.array(Acl, dtype=float))
        if np.all(np.abs(eig.real) > 1e-6):
            assert r_ss.closed_loop_right == int(np.sum(eig.real > 0))


def test_readers_agree():
    control = pytest.importorskip("control")
    import sympy.physics.control as spc

    rows = "1/(s+1), 2/(s+3); 1/(s+2), 1/(s-1)"
    ref = symstab.nyquist(rows)
    G = control.tf([[[1], [2]], [[1], [1]]], [[[1, 1], [1, 3]], [[1, 2], [1, -1]]])
    T = spc.TransferFunctionMatrix([[spc.TransferFunction(1, s + 1, s),
                                     spc.TransferFunction(2, s + 3, s)],
                                    [spc.TransferFunction(1, s + 2, s),
                                     spc.TransferFunction(1, s - 1, s)]])
    nested = [["1/(s+1)", "2/(s+3)"], ["1/(s+2)", "1/(s-1)"]]
    for loop in (G, T, nested, sp.Matrix([[1 / (s + 1), 2 / (s + 3)],
                                          [1 / (s + 2), 1 / (s - 1)]])):
        r = symstab.nyquist(loop)
        assert (r.open_loop_right, r.closed_loop_right, r.encirclements) == \
            (ref.open_loop_right, ref.closed_loop_right, ref.encirclements)


def test_feedback_gain_matrix_and_known_case():
    # L = [[1/(s-1), 0], [0, 1/(s+1)]] with K = 2I: s - 1 + 2 = s + 1, stable
    r = symstab.nyquist("1/(s-1), 0; 0, 1/(s+1)", feedback=[[2, 0], [0, 2]])
    assert (r.open_loop_right, r.encirclements, r.closed_loop_right) == (1, 1, 0)
    assert r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    # a non-square 1×2 plant with a 2×1 controller
    r = symstab.nyquist("1/(s+1), 1/(s+2)", feedback=[[1], [1]])
    assert r.closed_loop_right == 0
    text = str(r)
    assert "generalized Nyquist" in text and r"\toprule" in r.to_latex()


@pytest.mark.parametrize("call, match", [
    (lambda: symstab.nyquist("1/(s+1), 1/(s+2)"), "not square"),
    (lambda: symstab.nyquist("1/(s+1), 0; 0, 1/(s+2)", feedback=[[1, 0]]), "feedback must be"),
    (lambda: symstab.nyquist("1/(s+1), 0; 0, 1/(s+2)", gain=2), "feedback=K"),
    (lambda: symstab.nyquist("1/(s+1), 2; 1/(s+2)"), "same length"),
    (lambda: symstab.nyquist("s^2/(s+1), 0; 0, 1"), "improper"),
    (lambda: symstab.margins("1/(s+1), 0; 0, 1/(s+2)"), "channel="),
    (lambda: symstab.margins("1/(s+1), 0; 0, 1/(s+2)", channel=2), "channel must be"),
    (lambda: symstab.nyquist("1/(s+a), 0; 0, 1/(s+2)"), "symbols"),
])
def test_bad_input(call, match):
    with pytest.raises(InputError, match=match):
        call()


def test_plot_and_cli(tmp_path, capsys):
    r = symstab.nyquist("4/(s+1)^3, 0.5/(s+2); 0, 1/(s+3)")
    ax = r.plot()
    ax.figure.savefig(tmp_path / "loci.png")
    assert (tmp_path / "loci.png").stat().st_size > 5000
    from symstab.cli import main

    assert main(["nyquist", "1/(s+1), 2/(s+3); 0, 1/(s+2)"]) == 0
    assert "Z = P − N = 0" in capsys.readouterr().out


def test_stability_of_a_transfer_matrix_is_its_poles():
    L = symstab.TransferMatrix(sp.Matrix([[1 / (s + 1), 2 / (s + 3)], [0, 1 / (s - 2)]]), s)
    assert symstab.stability(L) is symstab.Verdict.UNSTABLE
    assert tuple(symstab.inertia(L)) == (2, 0, 1)


@pytest.mark.parametrize("entries", [
    ["2 exp(-0.5 s)/(s+1)", "1/(s+3)"],
    ["2 exp(-2 s)/(s+1)", "exp(-0.2 s)/(s^2 + s + 1)"],
    ["0.5 exp(-s)/(s-0.2)", "1/(s+2)"],
])
def test_delayed_diagonal_loops_are_the_siso_answers(entries):
    rows = f"{entries[0]}, 0; 0, {entries[1]}"
    r = symstab.nyquist(rows)
    siso = [symstab.nyquist(e) for e in entries]
    assert r.closed_loop_right == sum(x.closed_loop_right for x in siso)
    assert r.open_loop_right == sum(x.open_loop_right for x in siso)
    assert r.certificate is not None and not r.certificate.exact


def test_coupled_delayed_loop_against_the_hand_made_quasi_polynomial():
    """L = [[1/(s+1), 0.5 e^{-s}/(s+2)], [0.3 e^{-2s}/(s+1), 2 e^{-0.3 s}/(s+3)]]:
    (s+1)(s+2)(s+3)·det(I + L) written out by hand, counted by mikhailov."""
    r = symstab.nyquist("1/(s+1), 0.5 exp(-s)/(s+2); 0.3 exp(-2 s)/(s+1), "
                        "2 exp(-0.3 s)/(s+3)")
    hand = ("(s+1)(s+2)(s+3) + (s+2)(s+3) + 2 (s+1)(s+2) exp(-0.3 s) + 2 (s+2) exp(-0.3 s)"
            " - 0.15 (s+3) exp(-3 s)")
    assert r.closed_loop_right == symstab.mikhailov(hand, "s").right
    assert r.open_loop_poles.degree == 3
    for k in (4, 8):  # a larger gain on the delayed channel destabilises
        g = symstab.nyquist(f"1/(s+1), 0.5 exp(-s)/(s+2); 0.3 exp(-2 s)/(s+1), "
                            f"{k} exp(-0.3 s)/(s+3)")
        assert g.closed_loop_right == symstab.mikhailov(
            f"(s+1)(s+2)(s+3) + (s+2)(s+3) + {k} (s+1)(s+2) exp(-0.3 s) + {k} (s+2) "
            "exp(-0.3 s) - 0.15 (s+3) exp(-3 s)", "s").right


def test_discrete_mimo_margins_per_channel_and_refusals():
    control = pytest.importorskip("control")
    G = control.tf([[[0.5], [0]], [[0], [0.2]]], [[[1, -0.5], [1]], [[1], [1, -1]]], 0.1)
    m = symstab.margins(G, channel=1)
    ref = symstab.margins(control.tf([0.2], [1, -1], 0.1))
    assert m.dt is not None and m.phase_margin == pytest.approx(ref.phase_margin)
    with pytest.raises(InputError, match="discrete-time loop"):
        symstab.nyquist(G)
    with pytest.raises(InputError, match="channel delays"):
        symstab.margins("exp(-s)/(s+1), 0; 0, 1/(s+2)", channel=0)


# --- entries as typed: a factor an entry's numerator and denominator share is a hidden
# mode (issue 21.1), whichever form the loop came in

def _hidden_forms():
    import control
    from sympy.physics.control import TransferFunction as SymTF
    from sympy.physics.control import TransferFunctionMatrix

    s = sp.Symbol("s")
    yield "string", "(s-1)/((s-1)(s+1)), 0; 0, 1/(s+2)"
    yield "nested strings", [["(s-1)/((s-1)(s+1))", "0"], ["0", "1/(s+2)"]]
    yield "1x1 nested", [["(s-1)/((s-1)(s+1))"]]
    yield "control tf", control.tf([[[1, -1], [0]], [[0], [1]]],
                                   [[[1, 0, -1], [1]], [[1], [1, 2]]])
    yield "sympy TFM", TransferFunctionMatrix(
        [[SymTF(s - 1, (s - 1) * (s + 1), s), SymTF(0, 1, s)],
         [SymTF(0, 1, s), SymTF(1, s + 2, s)]])
    yield "model", symstab.TransferMatrix(sp.Matrix([[1 / (s + 1), 0], [0, 1 / (s + 2)]]), s,
                                          denominators=[[(s - 1) * (s + 1), 1], [1, s + 2]])
    yield "delayed entry", "(s-1) exp(-s)/((s-1)(s+1)), 0; 0, 1/(s+2)"


@pytest.mark.parametrize("name,loop", list(_hidden_forms()))
def test_hidden_modes_of_entries_are_kept(name, loop):
    r = symstab.nyquist(loop)
    assert r.verdict.name == "UNSTABLE", name
    assert r.closed_loop_right == 1 and r.open_loop_right == 1, name
    s = sp.Symbol("s")
    assert sp.expand(r.hidden_modes - (s - 1)) == 0, name
    assert r.hidden_inertia.right == 1
    assert "hidden modes" in str(r)


def test_hidden_modes_margins_channel_and_stability():
    loop = "(s-1)/((s-1)(s+1)), 0; 0, 1/(s+2)"
    assert symstab.margins(loop, channel=0).stable is False
    assert symstab.margins(loop, channel=1).stable is False
    assert symstab.stability(symstab.input.readers.as_transfer_matrix(loop)).name == "UNSTABLE"
    # without the shared factor the same loop is stable, at either channel
    assert symstab.margins("1/(s+1), 0; 0, 1/(s+2)", channel=0).stable is True


def test_hidden_mode_of_a_discrete_transfer_matrix():
    import control

    G = control.tf([[[1, -2], [0]], [[0], [1]]], [[[1, -3, 2], [1]], [[1], [1, 0.5]]], 0.1)
    assert symstab.stability(G).name == "UNSTABLE"  # z = 2 hidden in (z-2)/((z-1)(z-2))
    G2 = control.tf([[[1, -0.2], [0]], [[0], [1]]], [[[1, -0.7, 0.1], [1]], [[1], [1, 0.5]]],
                    0.1)
    assert symstab.stability(G2).name == "ASYMPTOTICALLY_STABLE"


def test_loop_at_a_time_closes_the_whole_loop():
    """d_i + k n_i is φ_ol·det(I + L diag(1, …, k, …, 1)) for every k."""
    s, k = sp.symbols("s k")
    text = "1/(s+1), 0.5/(s+2); 0.2/(s+1), 2/(s+3)"
    loop = symstab.input.readers.as_transfer_matrix(text)
    M = sp.Matrix(loop.entries)
    for channel in (0, 1):
        li = symstab.frequency.mimo.loop_at_a_time(text, channel)
        d = sp.Poly(li.den, s).as_expr()
        n = sp.Poly(li.num, s).as_expr()
        K = sp.diag(*[k if j == channel else 1 for j in range(2)])
        ratio = sp.cancel((d + k * n) / ((sp.eye(2) + M * K).det()))
        assert not ratio.has(k)  # the same closed loop for every gain k


def test_mimo_result_back_to_control_and_sympy_keeps_the_hidden_mode():
    r = symstab.nyquist("(s-1)/((s-1)(s+1)), 0; 0, 1/(s+2)")
    G = r.to_control()
    assert sorted(np.round(np.real(G.poles()), 9)) == [-2, -1, 1]
    assert symstab.nyquist(G).verdict.name == "UNSTABLE"
    T = r.to_sympy()
    assert symstab.nyquist(T).closed_loop_right == 1
    ss = symstab.nyquist(([[0, 1], [-2, -3]], [[1, 0], [0, 1]], [[1, 0], [0, 1]],
                          [[0, 0], [0, 0]]))
    assert ss.to_control().nstates == 2


# -- the McMillan denominator without minors ----------------------------------------------
@st.composite
def _transfer_matrices(draw):
    """Small matrices over few shared poles (so that minors cancel and repeat), zeros and
    repeated factors included."""
    s = sp.Symbol("s")
    p, m = draw(st.integers(1, 3)), draw(st.integers(1, 3))
    poles = [s + 1, s + 2, s - 1, s**2 + s + 1]
    rows = []
    for _ in range(p):
        row = []
        for _ in range(m):
            if draw(st.integers(0, 4)) == 0:
                row.append(sp.Integer(0))
                continue
            den = sp.Integer(1)
            for _ in range(draw(st.integers(0, 2))):
                den *= draw(st.sampled_from(poles))
            num = draw(st.integers(-3, 3)) + draw(st.integers(-1, 1)) * s
            row.append(num / den)
        rows.append(row)
    return sp.Matrix(rows)


@settings(max_examples=60, deadline=None)
@given(_transfer_matrices())
def test_coprime_factorization_pole_polynomial_equals_the_minors_lcm(L):
    from symstab.exact.transfer import (
        closed_loop_polynomial,
        minors_pole_polynomial,
        pole_polynomial,
    )

    s = sp.Symbol("s")
    phi = pole_polynomial(L, s)
    assert phi == minors_pole_polynomial(L, s)
    K = sp.eye(L.shape[1])[:, : L.shape[0]] if L.shape[1] >= L.shape[0] else \
        sp.eye(L.shape[0])[: L.shape[1], :]
    try:
        cl = closed_loop_polynomial(L, K, s, phi)
    except symstab.DegenerateError:
        assert sp.simplify((sp.eye(L.shape[0]) + L * K).det()) == 0
        return
    direct = sp.cancel((sp.eye(L.shape[0]) + L * K).det() * phi.as_expr())
    assert sp.expand(cl.as_expr() - direct) == 0
