/* The Motzkin double description of hyperfan.polyhedra.double_description, compiled.
 *
 * orthant_incidences(forms, n) computes exactly what python_orthant_incidences computes -- the
 * extreme rays of { w >= 0 : f . w >= 0 for f in forms } as primitive integer tuples, sorted,
 * and per constraint the bit mask of the rays where it vanishes, by the same Motzkin steps in
 * the same order as orthant_double_description -- on machine integers:
 * 64-bit coordinates with every product and sum checked for overflow, 64-bit zero sets.  When
 * the numbers or the constraints do not fit (an entry beyond 64 bits, an overflow on the way,
 * more than 64 constraints) it returns None and the caller runs the Python version, whose
 * integers are unbounded.  So the answer is always the exact one; this file only makes the
 * common case (small forms, a few dozen rays) fast.  The algorithm and why it is exact are
 * explained in double_description.py; the tests compare both versions on random input.
 */

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    int64_t *coords; /* count rows of n coordinates */
    uint64_t *zero;  /* count zero sets */
    Py_ssize_t count, capacity;
} RaySet;

static int ray_set_reserve(RaySet *set, Py_ssize_t capacity, int n) {
    if (capacity <= set->capacity)
        return 0;
    Py_ssize_t target = set->capacity ? set->capacity : 16;
    while (target < capacity)
        target *= 2;
    int64_t *coords = realloc(set->coords, (size_t)target * (size_t)n * sizeof(int64_t));
    if (coords == NULL)
        return -1;
    set->coords = coords;
    uint64_t *zero = realloc(set->zero, (size_t)target * sizeof(uint64_t));
    if (zero == NULL)
        return -1;
    set->zero = zero;
    set->capacity = target;
    return 0;
}

static void ray_set_free(RaySet *set) {
    free(set->coords);
    free(set->zero);
}

static int64_t gcd64(int64_t a, int64_t b) {
    /* arguments are non-negative (rays lie in the orthant) */
    while (b) {
        int64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* Read the forms into a k x n matrix of int64; 0 on success, 1 if an entry does not fit in
 * 64 bits, -1 on a Python error (wrong types, wrong lengths). */
static int read_forms(PyObject *forms, int n, int64_t **out, Py_ssize_t *count) {
    PyObject *seq = PySequence_Fast(forms, "forms must be a sequence of integer tuples");
    if (seq == NULL)
        return -1;
    Py_ssize_t k = PySequence_Fast_GET_SIZE(seq);
    int64_t *matrix = malloc((size_t)(k ? k : 1) * (size_t)n * sizeof(int64_t));
    if (matrix == NULL) {
        Py_DECREF(seq);
        PyErr_NoMemory();
        return -1;
    }
    int status = 0;
    for (Py_ssize_t i = 0; i < k && status == 0; i++) {
        PyObject *form = PySequence_Fast(PySequence_Fast_GET_ITEM(seq, i), "a form must be a sequence of integers");
        if (form == NULL) {
            status = -1;
            break;
        }
        if (PySequence_Fast_GET_SIZE(form) != n) {
            PyErr_Format(PyExc_ValueError, "form %zd has %zd entries, expected %d", i, PySequence_Fast_GET_SIZE(form), n);
            status = -1;
        }
        for (int j = 0; j < n && status == 0; j++) {
            PyObject *entry = PySequence_Fast_GET_ITEM(form, j);
            if (!PyLong_Check(entry)) {
                PyErr_SetString(PyExc_TypeError, "form entries must be Python integers");
                status = -1;
                break;
            }
            int overflow = 0;
            long long value = PyLong_AsLongLongAndOverflow(entry, &overflow);
            if (overflow) {
                status = 1;
                break;
            }
            if (value == -1 && PyErr_Occurred()) {
                status = -1;
                break;
            }
            matrix[i * n + j] = (int64_t)value;
        }
        Py_DECREF(form);
    }
    Py_DECREF(seq);
    if (status != 0) {
        free(matrix);
        return status;
    }
    *out = matrix;
    *count = k;
    return 0;
}

/* The double description; 0 on success, 1 on overflow, -1 on memory failure. */
static int motzkin(const int64_t *forms, Py_ssize_t k, int n, RaySet *result) {
    RaySet current = {0}, next = {0};
    int64_t *values = NULL;
    int status = 0;
    if (ray_set_reserve(&current, n, n) < 0)
        return -1;
    uint64_t everything = n == 64 ? UINT64_MAX : (((uint64_t)1 << n) - 1);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            current.coords[i * n + j] = i == j;
        current.zero[i] = everything ^ ((uint64_t)1 << i);
    }
    current.count = n;
    int need = n - 2; /* a 2-face of a pointed cone is cut out by at least n - 2 constraints */
    for (Py_ssize_t f = 0; f < k && status == 0; f++) {
        const int64_t *form = forms + f * n;
        uint64_t bit = (uint64_t)1 << (n + f);
        free(values);
        values = malloc((size_t)(current.count ? current.count : 1) * sizeof(int64_t));
        if (values == NULL) {
            status = -1;
            break;
        }
        Py_ssize_t negatives = 0, positives = 0;
        for (Py_ssize_t r = 0; r < current.count && status == 0; r++) {
            const int64_t *ray = current.coords + r * n;
            int64_t total = 0;
            for (int j = 0; j < n; j++) {
                int64_t product;
                if (__builtin_mul_overflow(form[j], ray[j], &product) || __builtin_add_overflow(total, product, &total)) {
                    status = 1;
                    break;
                }
            }
            values[r] = total;
            negatives += total < 0;
            positives += total > 0;
        }
        if (status != 0)
            break;
        if (negatives == 0) {
            for (Py_ssize_t r = 0; r < current.count; r++)
                if (values[r] == 0)
                    current.zero[r] |= bit;
            continue;
        }
        next.count = 0;
        if (ray_set_reserve(&next, current.count - negatives + positives * negatives, n) < 0) {
            status = -1;
            break;
        }
        for (Py_ssize_t r = 0; r < current.count; r++) {
            if (values[r] >= 0) {
                memcpy(next.coords + next.count * n, current.coords + r * n, (size_t)n * sizeof(int64_t));
                next.zero[next.count++] = values[r] == 0 ? current.zero[r] | bit : current.zero[r];
            }
        }
        for (Py_ssize_t i = 0; i < current.count && status == 0; i++) {
            if (values[i] <= 0)
                continue;
            uint64_t zi = current.zero[i];
            for (Py_ssize_t j = 0; j < current.count; j++) {
                if (values[j] >= 0)
                    continue;
                uint64_t common = zi & current.zero[j];
                if (__builtin_popcountll(common) < need)
                    continue;
                int on_face = 0; /* rays tight wherever both are; i and j themselves count */
                for (Py_ssize_t r = 0; r < current.count && on_face <= 2; r++)
                    on_face += (current.zero[r] & common) == common;
                if (on_face > 2)
                    continue; /* not adjacent */
                int64_t *combined = next.coords + next.count * n;
                const int64_t *ri = current.coords + i * n, *rj = current.coords + j * n;
                int64_t vi = values[i], vj = values[j], g = 0;
                for (int t = 0; t < n; t++) {
                    int64_t a, b;
                    if (__builtin_mul_overflow(vi, rj[t], &a) || __builtin_mul_overflow(vj, ri[t], &b) ||
                        __builtin_sub_overflow(a, b, &combined[t])) {
                        status = 1;
                        break;
                    }
                    g = gcd64(g, combined[t]);
                }
                if (status != 0)
                    break;
                if (g > 1)
                    for (int t = 0; t < n; t++)
                        combined[t] /= g;
                next.zero[next.count++] = common | bit;
            }
        }
        RaySet swap = current;
        current = next;
        next = swap;
    }
    free(values);
    ray_set_free(&next);
    if (status != 0) {
        ray_set_free(&current);
        return status;
    }
    *result = current;
    return 0;
}

/* Lexicographic order of rays (as Python compares tuples), through an index array. */
static const int64_t *sort_coords;
static int sort_n;

static int compare_rays(const void *a, const void *b) {
    const int64_t *x = sort_coords + *(const Py_ssize_t *)a * sort_n, *y = sort_coords + *(const Py_ssize_t *)b * sort_n;
    for (int j = 0; j < sort_n; j++)
        if (x[j] != y[j])
            return x[j] < y[j] ? -1 : 1;
    return 0;
}

/* A Python int with bit i set for every i with bits[i] nonzero. */
static PyObject *mask_from_flags(const unsigned char *bits, Py_ssize_t count) {
    if (count <= 64) {
        uint64_t mask = 0;
        for (Py_ssize_t i = 0; i < count; i++)
            if (bits[i])
                mask |= (uint64_t)1 << i;
        return PyLong_FromUnsignedLongLong(mask);
    }
    PyObject *mask = PyLong_FromLong(0);
    for (Py_ssize_t i = 0; i < count && mask != NULL; i++) {
        if (!bits[i])
            continue;
        PyObject *one = PyLong_FromLong(1), *shift = PyLong_FromSsize_t(i), *bit = NULL, *updated = NULL;
        if (one != NULL && shift != NULL)
            bit = PyNumber_Lshift(one, shift);
        if (bit != NULL)
            updated = PyNumber_Or(mask, bit);
        Py_XDECREF(one);
        Py_XDECREF(shift);
        Py_XDECREF(bit);
        Py_DECREF(mask);
        mask = updated;
    }
    return mask;
}

/* (sorted rays, for each constraint the mask of the sorted rays where it is tight). */
static PyObject *to_python_incidences(const RaySet *set, int n, Py_ssize_t constraints) {
    Py_ssize_t count = set->count;
    Py_ssize_t *order = malloc((size_t)(count ? count : 1) * sizeof(Py_ssize_t));
    unsigned char *flags = malloc((size_t)(count ? count : 1));
    PyObject *rays = NULL, *masks = NULL, *answer = NULL;
    if (order == NULL || flags == NULL) {
        PyErr_NoMemory();
        goto done;
    }
    for (Py_ssize_t r = 0; r < count; r++)
        order[r] = r;
    sort_coords = set->coords;
    sort_n = n;
    qsort(order, (size_t)count, sizeof(Py_ssize_t), compare_rays);
    rays = PyTuple_New(count);
    masks = PyList_New(constraints);
    if (rays == NULL || masks == NULL)
        goto done;
    for (Py_ssize_t r = 0; r < count; r++) {
        PyObject *ray = PyTuple_New(n);
        if (ray == NULL)
            goto done;
        PyTuple_SET_ITEM(rays, r, ray);
        for (int j = 0; j < n; j++) {
            PyObject *x = PyLong_FromLongLong(set->coords[order[r] * n + j]);
            if (x == NULL)
                goto done;
            PyTuple_SET_ITEM(ray, j, x);
        }
    }
    for (Py_ssize_t c = 0; c < constraints; c++) {
        uint64_t bit = (uint64_t)1 << c;
        for (Py_ssize_t r = 0; r < count; r++)
            flags[r] = (set->zero[order[r]] & bit) != 0;
        PyObject *mask = mask_from_flags(flags, count);
        if (mask == NULL)
            goto done;
        PyList_SET_ITEM(masks, c, mask);
    }
    answer = PyTuple_Pack(2, rays, masks);
done:
    free(order);
    free(flags);
    Py_XDECREF(rays);
    Py_XDECREF(masks);
    return answer;
}

/* Parse (forms, n), run the double description; 1 with the rays in *result, 0 when it
 * declines (None is the answer), -1 on an error. */
static int run(PyObject *args, int *n_out, Py_ssize_t *k_out, RaySet *result) {
    PyObject *forms;
    int n;
    if (!PyArg_ParseTuple(args, "Oi:orthant_incidences", &forms, &n))
        return -1;
    if (n < 1) {
        PyErr_SetString(PyExc_ValueError, "the ambient dimension must be positive");
        return -1;
    }
    Py_ssize_t k = PyObject_Length(forms);
    if (k < 0)
        return -1;
    if (n + k > 64)
        return 0; /* zero sets would not fit in 64 bits */
    int64_t *matrix = NULL;
    int status = read_forms(forms, n, &matrix, &k);
    if (status < 0)
        return -1;
    if (status > 0)
        return 0;
    status = motzkin(matrix, k, n, result);
    free(matrix);
    if (status < 0) {
        PyErr_NoMemory();
        return -1;
    }
    if (status > 0)
        return 0;
    *n_out = n;
    *k_out = k;
    return 1;
}

static PyObject *orthant_incidences(PyObject *module, PyObject *args) {
    (void)module;
    RaySet result = {0};
    int n;
    Py_ssize_t k;
    int status = run(args, &n, &k, &result);
    if (status <= 0) {
        if (status < 0)
            return NULL;
        Py_RETURN_NONE;
    }
    PyObject *answer = to_python_incidences(&result, n, n + k);
    ray_set_free(&result);
    return answer;
}

static PyMethodDef methods[] = {
    {"orthant_incidences", orthant_incidences, METH_VARARGS,
     "orthant_incidences(forms, n) -> (rays, masks) or None\n\n"
     "The same double description, the rays sorted (as tuples compare) and, for each constraint\n"
     "(w_0 >= 0, ..., w_{n-1} >= 0, then the forms), the bit mask of the sorted rays where it\n"
     "vanishes; None when the numbers do not fit."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_motzkin", "The compiled Motzkin double description (see double_description.py).", -1, methods,
    NULL, NULL, NULL, NULL,
};

PyMODINIT_FUNC PyInit__motzkin(void) { return PyModule_Create(&module); }
