/*
 * test_arrow.c - the arrow-structured solve of the ODE layer's linearly
 * implicit method (lib/sim/arrow.h) against a dense LU of the same matrix,
 * and its checks of the shape.
 */
#include <string.h>

#include "testutil.h"
#include "sim/arrow.h"

/* A bearing's shape: a border of 6, 14 blocks of 3, interleaved in y the
 * way a state layout interleaves them (each block's components nk apart). */
#define NB 6
#define NK 14
#define BS 3
#define N (NB + NK * BS)

static void bearing_like_shape(size_t *index)
{
    for (size_t i = 0; i < NB; i++)
        index[i] = i;
    for (size_t k = 0; k < NK; k++)
        for (size_t c = 0; c < BS; c++)
            index[NB + k * BS + c] = NB + c * NK + k;
}

/* A fixed linear congruential sequence in [-scale, scale]: the test is the
 * same on every machine. */
static double next_random(uint64_t *s, double scale)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return scale * (2.0 * (double)(*s >> 11) / 9007199254740992.0 - 1.0);
}

static void fill(double *v, size_t count, uint64_t *s, double scale)
{
    for (size_t i = 0; i < count; i++)
        v[i] = next_random(s, scale);
}

/* sigma I - J as a dense matrix in y's order. */
static void dense_of(const cfi_arrow *a, const size_t *index, double sigma, double *m)
{
    const cfi_jacobian *J = &a->jac;
    memset(m, 0, N * N * sizeof *m);
    for (size_t i = 0; i < NB; i++)
        for (size_t j = 0; j < NB; j++)
            m[index[i] * N + index[j]] = -J->border[i * NB + j];
    for (size_t k = 0; k < NK; k++) {
        const size_t *blk = index + NB + k * BS;
        for (size_t i = 0; i < BS; i++) {
            for (size_t j = 0; j < NB; j++) {
                m[index[j] * N + blk[i]] = -J->up[k * NB * BS + j * BS + i];
                m[blk[i] * N + index[j]] = -J->down[k * BS * NB + i * NB + j];
            }
            for (size_t j = 0; j < BS; j++)
                m[blk[i] * N + blk[j]] = -J->diag[k * BS * BS + i * BS + j];
        }
    }
    for (size_t i = 0; i < N; i++)
        m[i * N + i] += sigma;
}

/* Adds -CYCLE P to an m x m part of J, P the cyclic shift: sigma I - J
 * then has its largest entry of each column off the diagonal, so every
 * factorisation must pivot, and stays well conditioned (its eigenvalues
 * sigma + CYCLE w, w the m-th roots of unity, are at least CYCLE - sigma
 * from 0). */
#define CYCLE 10.0
static void add_cycle(double *part, size_t m)
{
    for (size_t i = 0; i < m; i++)
        part[i * m + (i + 1) % m] -= CYCLE;
}

/* The arrow solve against solve_dense on the same matrix; sigma 10 and
 * entries of at most 0.1 (diagonally dominant: no pivoting), or sigma 1
 * with the cycles (pivoting everywhere). */
static void check_against_dense(int pivoting)
{
    size_t index[N];
    bearing_like_shape(index);
    cfi_arrow_shape shape = {NB, NK, BS, index};
    cfi_arrow a;
    assert_int_equal(cfi_arrow_init(&a, N, &shape), CF_OK);
    uint64_t seed = 14;
    double sigma = pivoting ? 1.0 : 10.0;
    fill(a.jac.border, NB * NB, &seed, 0.1);
    fill(a.jac.up, NK * NB * BS, &seed, 0.1);
    fill(a.jac.down, NK * BS * NB, &seed, 0.1);
    fill(a.jac.diag, NK * BS * BS, &seed, 0.1);
    if (pivoting) {
        add_cycle(a.jac.border, NB);
        for (size_t k = 0; k < NK; k++)
            add_cycle(a.jac.diag + k * BS * BS, BS);
    }
    static double m[N * N];
    double x[N], lu[N];
    fill(x, N, &seed, 1.0);
    memcpy(lu, x, sizeof x);
    dense_of(&a, index, sigma, m);
    solve_dense(N, m, lu);
    assert_int_equal(cfi_arrow_factor(&a, sigma), CF_OK);
    cfi_arrow_solve(&a, x);
    /* both solve the same well-conditioned system (condition number below
     * 3 without the cycles, some 10 with them): they agree to some hundreds
     * of ulps of |x| <~ 1 */
    for (size_t i = 0; i < N; i++)
        assert_abs(x[i], lu[i], 1e-13);
    cfi_arrow_free(&a);
    cfi_arrow_free(&a); /* twice is harmless */
}

static void test_solve_matches_dense_lu(void **state)
{
    (void)state;
    check_against_dense(0);
}

static void test_solve_with_pivoting_matches_dense_lu(void **state)
{
    (void)state;
    check_against_dense(1);
}

/* The second factorisation uses sigma alone, not what the first left. */
static void test_refactor_with_new_sigma(void **state)
{
    (void)state;
    size_t index[N];
    bearing_like_shape(index);
    cfi_arrow_shape shape = {NB, NK, BS, index};
    cfi_arrow a;
    assert_int_equal(cfi_arrow_init(&a, N, &shape), CF_OK);
    double x[N];
    for (size_t i = 0; i < N; i++)
        x[i] = (double)i;
    /* J = 0: (sigma I)^-1 x = x / sigma, exactly for sigma a power of 2 */
    assert_int_equal(cfi_arrow_factor(&a, 3.0), CF_OK);
    assert_int_equal(cfi_arrow_factor(&a, 4.0), CF_OK);
    cfi_arrow_solve(&a, x);
    for (size_t i = 0; i < N; i++)
        assert_true(x[i] == (double)i / 4.0);
    /* sigma 0 with J = 0 is singular */
    assert_int_equal(cfi_arrow_factor(&a, 0.0), CF_ENONFINITE);
    cfi_arrow_free(&a);
}

static void test_shape_checks(void **state)
{
    (void)state;
    size_t index[N];
    bearing_like_shape(index);
    cfi_arrow a;
    cfi_arrow_shape shape = {NB, NK, BS, index};
    assert_int_equal(cfi_arrow_init(&a, N + 1, &shape), CF_EINVAL); /* one missing */
    index[N - 1] = index[0];
    assert_int_equal(cfi_arrow_init(&a, N, &shape), CF_EINVAL); /* repeated */
    index[N - 1] = N;
    assert_int_equal(cfi_arrow_init(&a, N, &shape), CF_EINVAL); /* out of range */
    bearing_like_shape(index);
    shape.nb = 0;
    assert_int_equal(cfi_arrow_init(&a, N, &shape), CF_EINVAL); /* no border */
    assert_int_equal(cfi_arrow_init(&a, N, NULL), CF_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_solve_matches_dense_lu),
        cmocka_unit_test(test_solve_with_pivoting_matches_dense_lu),
        cmocka_unit_test(test_refactor_with_new_sigma),
        cmocka_unit_test(test_shape_checks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
