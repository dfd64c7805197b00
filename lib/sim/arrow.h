/*
 * arrow.h - the Jacobian of the ODE layer's linearly implicit method and
 * the solve of (sigma I - J) x = r with it (internal, never exported).
 *
 * J is an arrow matrix: a border of nb components coupled to everything (a
 * bearing's ring), and nk diagonal blocks of bs components each (its
 * balls), coupled to the border but not to each other. A shape lists
 * which components of y are the border and which form each block; together
 * they must cover every component once. Elimination of the blocks leaves
 * the Schur complement on the border,
 *     S = M_rr - sum_k M_rk M_kk^-1 M_kr,   M = sigma I - J,
 * so a factorisation costs O(nk (bs^3 + nb^2 bs) + nb^3) and a solve
 * O(nk nb bs + nb^2): linear in the number of blocks. A shape with no
 * blocks is a dense matrix on the border alone.
 *
 * Nothing here allocates after cfi_arrow_init.
 */
#ifndef CAGEFREE_ARROW_H
#define CAGEFREE_ARROW_H

#include <stddef.h>

/* The most components of a block: a block's inverse is formed. */
#define CFI_ARROW_MAX_BLOCK 8

/* Which components of y are the border, and which each block. */
typedef struct cfi_arrow_shape {
    size_t nb;            /* border components, >= 1 */
    size_t nk, bs;        /* blocks, and the components of each (1 <= bs <=
                             CFI_ARROW_MAX_BLOCK when nk > 0) */
    const size_t *index;  /* nb + nk bs indices into y: the border's, then block 0's,
                             block 1's, ...; copied */
} cfi_arrow_shape;

/*
 * J's parts, which a Jacobian hook fills (row-major each):
 *   border  nb x nb      d f_border / d y_border
 *   up      nk x nb x bs d f_border / d y_block_k, block k's at k nb bs
 *   down    nk x bs x nb d f_block_k / d y_border, block k's at k bs nb
 *   diag    nk x bs x bs d f_block_k / d y_block_k, block k's at k bs bs
 *   dfdt    n            d f / dt, in y's order (0 for an autonomous f)
 * Entries are in the order of the shape's index lists. A hook that leaves
 * a coupling out (sets it 0) gives an approximate J, which a W-method
 * tolerates without losing its order.
 */
typedef struct cfi_jacobian {
    size_t nb, nk, bs;
    double *border, *up, *down, *diag, *dfdt;
    unsigned long evals; /* the hook's count of its evaluations of f */
} cfi_jacobian;

typedef struct cfi_arrow {
    size_t n;
    cfi_jacobian jac;
    size_t *index;     /* the shape's, nb + nk bs */
    double *mem;
    double *schur;     /* nb x nb: S, factored in place */
    double *blocks;    /* nk x bs x bs: M_kk^-1 */
    double *coupling;  /* nk x bs x nb: M_kk^-1 M_kr */
    double *gathered;  /* nb + nk bs: the right-hand side in the shape's order */
    size_t *pivots;    /* nb + nk bs: S's row swaps, then each block's */
} cfi_arrow;

/* Check the shape against dimension n (CF_EINVAL: an index out of range,
 * repeated or missing, or blocks too large; CF_ENOMEM) and allocate a zero
 * J. */
int cfi_arrow_init(cfi_arrow *a, size_t n, const cfi_arrow_shape *shape);

/* Release; a may be NULL, and freeing twice is harmless. */
void cfi_arrow_free(cfi_arrow *a);

/* Factor sigma I - J: LU with partial pivoting of S, and every block's
 * inverse from its own.
 * CF_OK, or CF_ENONFINITE when a pivot is 0 or not finite (then no solve). */
int cfi_arrow_factor(cfi_arrow *a, double sigma);

/* x = (sigma I - J)^-1 x, in y's order, with the last factorisation. */
void cfi_arrow_solve(cfi_arrow *a, double *x);

#endif /* CAGEFREE_ARROW_H */
