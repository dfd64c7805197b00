/*
 * arrow.c - the arrow-structured Jacobian of the ODE layer and its linear
 * solve by the Schur complement on the border (arrow.h): small dense LU
 * factorisations with partial pivoting, one per block and one for the
 * border, so that the cost grows with the number of blocks, not its cube.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "common/common.h"
#include "sim/arrow.h"

/* ---- small dense LU ----------------------------------------------------- */

/* a (n x n, row-major) = P L U in place, L unit lower; piv[i] the row
 * swapped with row i. 0, or -1 at a zero or non-finite pivot. */
static int lu_factor(double *a, size_t n, size_t *piv)
{
    for (size_t c = 0; c < n; c++) {
        size_t p = c;
        for (size_t r = c + 1; r < n; r++)
            if (fabs(a[r * n + c]) > fabs(a[p * n + c]))
                p = r;
        piv[c] = p;
        if (!(isfinite(a[p * n + c]) && a[p * n + c] != 0.0))
            return -1;
        for (size_t j = 0; p != c && j < n; j++) {
            double s = a[c * n + j];
            a[c * n + j] = a[p * n + j];
            a[p * n + j] = s;
        }
        for (size_t r = c + 1; r < n; r++) {
            double l = a[r * n + c] /= a[c * n + c];
            for (size_t j = c + 1; j < n; j++)
                a[r * n + j] -= l * a[c * n + j];
        }
    }
    return 0;
}

/* x = (P L U)^-1 x, x's entries stride apart (a column of a row-major
 * matrix, or a vector at stride 1). The factorisation swapped whole rows,
 * L's part included (as LAPACK's getrf does), so every swap comes before
 * the substitutions. */
static void lu_solve(const double *a, size_t n, const size_t *piv, double *x, size_t stride)
{
    for (size_t c = 0; c < n; c++) {
        double s = x[c * stride];
        x[c * stride] = x[piv[c] * stride];
        x[piv[c] * stride] = s;
    }
    for (size_t c = 0; c < n; c++)
        for (size_t r = c + 1; r < n; r++)
            x[r * stride] -= a[r * n + c] * x[c * stride];
    for (size_t c = n; c-- > 0;) {
        for (size_t j = c + 1; j < n; j++)
            x[c * stride] -= a[c * n + j] * x[j * stride];
        x[c * stride] /= a[c * n + c];
    }
}

/* ---- workspace ---------------------------------------------------------- */

/* Every component once: the shape partitions 0..n-1. */
static int check_shape(size_t n, const cfi_arrow_shape *s)
{
    if (!s || !s->index || s->nb == 0 || (s->nk > 0 && s->bs == 0))
        return CF_EINVAL;
    if (s->nk > 0 && s->bs > (SIZE_MAX - s->nb) / s->nk)
        return CF_EINVAL;
    if (s->nb + s->nk * s->bs != n || s->bs > CFI_ARROW_MAX_BLOCK)
        return CF_EINVAL;
    unsigned char *seen = calloc(n, 1);
    if (!seen)
        return CF_ENOMEM;
    int rc = CF_OK;
    for (size_t p = 0; p < n && rc == CF_OK; p++) {
        if (s->index[p] >= n || seen[s->index[p]])
            rc = CF_EINVAL;
        else
            seen[s->index[p]] = 1;
    }
    free(seen);
    return rc;
}

static double *take(double **cursor, size_t count)
{
    double *p = *cursor;
    *cursor += count;
    return p;
}

int cfi_arrow_init(cfi_arrow *a, size_t n, const cfi_arrow_shape *shape)
{
    int rc = check_shape(n, shape);
    if (rc != CF_OK)
        return rc;
    size_t nb = shape->nb, nk = shape->nk, bs = shape->bs;
    size_t doubles = 2 * nb * nb + nk * (3 * nb * bs + 2 * bs * bs) + 2 * n;
    cfi_arrow w = {.n = n, .jac = {nb, nk, bs, NULL, NULL, NULL, NULL, NULL, 0}};
    w.mem = calloc(doubles, sizeof(double));
    w.index = malloc(n * sizeof *w.index);
    w.pivots = malloc(n * sizeof *w.pivots);
    if (!w.mem || !w.index || !w.pivots) {
        cfi_arrow_free(&w);
        return CF_ENOMEM;
    }
    memcpy(w.index, shape->index, n * sizeof *w.index);
    double *c = w.mem;
    w.jac.border = take(&c, nb * nb);
    w.jac.up = take(&c, nk * nb * bs);
    w.jac.down = take(&c, nk * bs * nb);
    w.jac.diag = take(&c, nk * bs * bs);
    w.jac.dfdt = take(&c, n);
    w.schur = take(&c, nb * nb);
    w.blocks = take(&c, nk * bs * bs);
    w.coupling = take(&c, nk * bs * nb);
    w.gathered = take(&c, n);
    *a = w;
    return CF_OK;
}

void cfi_arrow_free(cfi_arrow *a)
{
    if (!a)
        return;
    free(a->mem);
    free(a->index);
    free(a->pivots);
    memset(a, 0, sizeof *a);
}

/* ---- factor and solve --------------------------------------------------- */

/* out = sigma I - in, both m x m. */
static void shifted(double *out, const double *in, size_t m, double sigma)
{
    for (size_t i = 0; i < m * m; i++)
        out[i] = -in[i];
    for (size_t i = 0; i < m; i++)
        out[i * m + i] += sigma;
}

/* Block k: M_kk^-1 formed (from its LU, a block being a few components:
 * applying the inverse then costs bs^2 products, not a substitution's
 * loops), its coupling W_k = M_kk^-1 M_kr with M_kr = -down_k, and its
 * share + up_k W_k of S. */
static int factor_block(cfi_arrow *a, size_t k, double sigma)
{
    const cfi_jacobian *J = &a->jac;
    size_t nb = J->nb, bs = J->bs;
    double *inv = a->blocks + k * bs * bs, *w = a->coupling + k * bs * nb;
    double m[CFI_ARROW_MAX_BLOCK * CFI_ARROW_MAX_BLOCK];
    size_t *piv = a->pivots + nb + k * bs;
    shifted(m, J->diag + k * bs * bs, bs, sigma);
    if (lu_factor(m, bs, piv) != 0)
        return CF_ENONFINITE;
    for (size_t i = 0; i < bs * bs; i++)
        inv[i] = i % (bs + 1) == 0 ? 1.0 : 0.0;
    for (size_t col = 0; col < bs; col++)
        lu_solve(m, bs, piv, inv + col, bs);
    const double *down = J->down + k * bs * nb, *up = J->up + k * nb * bs;
    for (size_t i = 0; i < bs; i++)
        for (size_t col = 0; col < nb; col++) {
            double sum = 0.0;
            for (size_t l = 0; l < bs; l++)
                sum -= inv[i * bs + l] * down[l * nb + col];
            w[i * nb + col] = sum;
        }
    for (size_t r = 0; r < nb; r++)
        for (size_t i = 0; i < bs; i++)
            for (size_t col = 0; col < nb; col++)
                a->schur[r * nb + col] += up[r * bs + i] * w[i * nb + col];
    return CF_OK;
}

int cfi_arrow_factor(cfi_arrow *a, double sigma)
{
    const cfi_jacobian *J = &a->jac;
    shifted(a->schur, J->border, J->nb, sigma);
    for (size_t k = 0; k < J->nk; k++)
        if (factor_block(a, k, sigma) != CF_OK)
            return CF_ENONFINITE;
    if (lu_factor(a->schur, J->nb, a->pivots) != 0)
        return CF_ENONFINITE;
    for (size_t i = 0; i < J->nb * J->nb; i++)
        if (!isfinite(a->schur[i]))
            return CF_ENONFINITE;
    return CF_OK;
}

void cfi_arrow_solve(cfi_arrow *a, double *x)
{
    const cfi_jacobian *J = &a->jac;
    size_t nb = J->nb, bs = J->bs;
    double *g = a->gathered, *r = g;
    for (size_t p = 0; p < a->n; p++)
        g[p] = x[a->index[p]];
    for (size_t k = 0; k < J->nk; k++) {
        double *z = g + nb + k * bs, rk[CFI_ARROW_MAX_BLOCK];
        const double *up = J->up + k * nb * bs, *inv = a->blocks + k * bs * bs;
        memcpy(rk, z, bs * sizeof *rk);
        for (size_t i = 0; i < bs; i++) {
            double sum = 0.0;
            for (size_t j = 0; j < bs; j++)
                sum += inv[i * bs + j] * rk[j];
            z[i] = sum;
        }
        for (size_t i = 0; i < nb; i++)
            for (size_t j = 0; j < bs; j++)
                r[i] += up[i * bs + j] * z[j];
    }
    lu_solve(a->schur, nb, a->pivots, r, 1);
    for (size_t k = 0; k < J->nk; k++) {
        double *z = g + nb + k * bs;
        const double *w = a->coupling + k * bs * nb;
        for (size_t i = 0; i < bs; i++)
            for (size_t j = 0; j < nb; j++)
                z[i] -= w[i * nb + j] * r[j];
    }
    for (size_t p = 0; p < a->n; p++)
        x[a->index[p]] = g[p];
}
