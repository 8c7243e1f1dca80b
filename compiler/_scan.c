/* gencompile._scan: the number tokens of a literal list's text, found and read in one
 * pass (the compiled twin of literal_tokens.number_tokens and Tokens.values, whose
 * docstrings give the rules; the tests compare the two on random texts).
 *
 * scan(raw) -> (masked, tokens); tokens = (starts, ends, exponents, values, integer)
 *   masked     the skeleton: each token one byte MARK (1), every other byte kept
 *   starts     bytearray of int64: token k is raw[starts[k]:ends[k]]
 *   ends       bytearray of int64
 *   exponents  whether e and E were number characters (a run touched one)
 *   values     bytearray of float64, each token's value
 *   integer    bytearray of bool, 1 where a token has neither dot nor exponent
 * items(raw, head) -> (skeletons, group, starts, lines, newlines, tokens): the same for
 *   a block list's items (literal_tokens.list_items, whose docstring says what each is).
 * A text outside the subset the fast path reads raises ValueError.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>
#include <string.h>

#define MARK 1

enum { C_OUT = 1, C_NUM = 2, C_DIGIT = 4, C_EXP = 8, C_BEFORE = 16, C_AFTER = 32 };
static unsigned char cls[256];

static void init_classes(void)
{
    const char *out = "&*!#'\"|>%@`?\\";
    for (int c = 0; c < 32; c++) cls[c] |= C_OUT;
    for (int c = 127; c < 256; c++) cls[c] |= C_OUT;
    for (const char *p = out; *p; p++) cls[(unsigned char)*p] |= C_OUT;
    cls['\n'] &= ~C_OUT;
    for (int c = '0'; c <= '9'; c++) cls[c] |= C_NUM | C_DIGIT;
    cls['.'] |= C_NUM; cls['+'] |= C_NUM; cls['-'] |= C_NUM;
    cls['e'] |= C_EXP; cls['E'] |= C_EXP;
    for (const char *p = " [{,\n"; *p; p++) cls[(unsigned char)*p] |= C_BEFORE;
    for (const char *p = " ,]}\n"; *p; p++) cls[(unsigned char)*p] |= C_AFTER;
}

typedef struct {
    int64_t *at;          /* where each item after the first starts in the text */
    int64_t *cut;         /* and where its `\n- ` head stands in the skeleton text */
    int64_t *line;        /* and the newlines before it */
    Py_ssize_t n, cap;
} Heads;

typedef struct {
    int64_t *s, *e;       /* the data of columns[0..3], bytearrays handed out at the end */
    double *v;
    char *integer;
    PyObject *columns[4];
    int positions;        /* 0: only the values (starts, ends and integer left out) */
    Py_ssize_t n, cap;
    char *masked;
    Py_ssize_t mlen;
    const unsigned char *head;   /* NULL: no items to find */
    Py_ssize_t head_len, newlines;
    Heads items;
} Out;

static const double POWERS[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10,
                                1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
                                1e20, 1e21, 1e22};

/* `-?(?:0|[1-9][0-9]*)\.[0-9]+[eE][-+][0-9]+`, the only exponent form YAML reads. */
static int strict_exponent(const unsigned char *t, Py_ssize_t n)
{
    Py_ssize_t i = 0;
    if (i < n && t[i] == '-') i++;
    if (i >= n || !(cls[t[i]] & C_DIGIT)) return 0;
    if (t[i] == '0') i++;
    else while (i < n && (cls[t[i]] & C_DIGIT)) i++;
    if (i >= n || t[i] != '.') return 0;
    i++;
    Py_ssize_t d = i;
    while (i < n && (cls[t[i]] & C_DIGIT)) i++;
    if (i == d || i >= n || !(cls[t[i]] & C_EXP)) return 0;
    i++;
    if (i >= n || (t[i] != '-' && t[i] != '+')) return 0;
    i++;
    d = i;
    while (i < n && (cls[t[i]] & C_DIGIT)) i++;
    return i > d && i == n;
}

/* One token's value, checked for JSON's grammar; 0 when it is outside it. */
static int read_token(const unsigned char *t, Py_ssize_t n, double *value, char *integer)
{
    int neg = t[0] == '-', exp = 0, dots = 0, digits = 0, scale = 0;
    int64_t mantissa = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        unsigned char c = t[i];
        if (cls[c] & C_DIGIT) {
            if (digits < 18) mantissa = mantissa * 10 + (c - '0');
            digits++;
            scale += dots > 0;
        } else if (c == '.') dots++;
        else if (cls[c] & C_EXP) exp = 1;
        else if (c == '+' || i > 0) {          /* a plus, or a minus after the start */
            if (!exp) return 0;
        }
    }
    if (exp) {
        if (!strict_exponent(t, n)) return 0;
    } else {
        Py_ssize_t f = neg;
        if (f >= n || !(cls[t[f]] & C_DIGIT)) return 0;          /* a digit first */
        if (!(cls[t[n - 1]] & C_DIGIT)) return 0;                /* and last */
        if (dots > 1) return 0;
        if (t[f] == '0' && n > f + 1 && t[f + 1] != '.') return 0;   /* 010 */
    }
    *integer = !dots && !exp;
    if (!exp && digits <= 15) {
        double v = (double)mantissa / POWERS[scale];
        *value = neg ? -v : v;
        return 1;
    }
    char buf[64];
    char *text = n < (Py_ssize_t)sizeof buf ? buf : PyMem_Malloc(n + 1);
    if (text == NULL) { PyErr_NoMemory(); return -1; }
    memcpy(text, t, n);
    text[n] = 0;
    *value = PyOS_string_to_double(text, NULL, NULL);
    if (text != buf) PyMem_Free(text);
    if (*value == -1.0 && PyErr_Occurred()) return -1;
    return 1;
}

static int grow_heads(Heads *h)
{
    Py_ssize_t cap = h->cap ? 2 * h->cap : 1024;
    int64_t *a = PyMem_Realloc(h->at, cap * sizeof *a);
    if (a) h->at = a;
    int64_t *c = PyMem_Realloc(h->cut, cap * sizeof *c);
    if (c) h->cut = c;
    int64_t *l = PyMem_Realloc(h->line, cap * sizeof *l);
    if (l) h->line = l;
    if (!a || !c || !l) { PyErr_NoMemory(); return -1; }
    h->cap = cap;
    return 0;
}

static const Py_ssize_t WIDTH[4] = {sizeof(int64_t), sizeof(int64_t), sizeof(double), 1};

/* Room for twice the tokens, in the bytearrays themselves: no copy when they are handed out. */
static int grow(Out *o)
{
    Py_ssize_t cap = o->cap ? 2 * o->cap : 4096;
    for (int k = 0; k < 4; k++) {
        if (!o->positions && k != 2) continue;
        if (o->columns[k] == NULL && (o->columns[k] = PyByteArray_FromStringAndSize(NULL, 0)) == NULL)
            return -1;
        if (PyByteArray_Resize(o->columns[k], cap * WIDTH[k]) < 0) return -1;
    }
    o->v = (double *)PyByteArray_AS_STRING(o->columns[2]);
    if (o->positions) {
        o->s = (int64_t *)PyByteArray_AS_STRING(o->columns[0]);
        o->e = (int64_t *)PyByteArray_AS_STRING(o->columns[1]);
        o->integer = PyByteArray_AS_STRING(o->columns[3]);
    }
    o->cap = cap;
    return 0;
}

/* Every run of number characters (with or without e and E among them): tokens into `o`,
 * the skeleton into o->masked. Returns 1 done, 2 when e or E touches a run (scan again
 * with them as number characters), 0 for a token outside JSON's grammar, -1 with an
 * error set (a ValueError for a byte outside the subset). */
static int runs(const unsigned char *b, Py_ssize_t size, int with_exp, Out *o)
{
    unsigned char num = with_exp ? (C_NUM | C_EXP) : C_NUM;
    char *m = o->masked;                 /* locals: the loop is most of the time */
    Py_ssize_t i = 0, mlen = 0, newlines = 0;
    o->n = 0;
    o->items.n = 0;
    while (i < size) {
        unsigned char c = b[i], k = cls[c];
        if (!(k & num)) {
            if (k & C_OUT) {
                PyErr_SetString(PyExc_ValueError, "a byte outside the fast path's subset");
                return -1;
            }
            if (c == '\n') {
                if (o->head && size - i >= o->head_len
                        && memcmp(b + i + 1, o->head + 1, o->head_len - 1) == 0) {
                    Heads *h = &o->items;
                    if (h->n == h->cap && grow_heads(h) < 0) return -1;
                    h->at[h->n] = i + 1;
                    h->cut[h->n] = mlen;
                    h->line[h->n] = newlines + 1;
                    h->n++;
                }
                newlines++;
            }
            m[mlen++] = c;
            i++;
            continue;
        }
        Py_ssize_t s = i;
        int digit = 0;
        while (i < size && (cls[b[i]] & num)) digit |= cls[b[i++]] & C_DIGIT;
        Py_ssize_t e = i;
        if (!with_exp && ((s > 0 && (cls[b[s - 1]] & C_EXP)) || (e < size && (cls[b[e]] & C_EXP))))
            return 2;
        int token = digit && (s == 0 || (cls[b[s - 1]] & C_BEFORE))
                    && (e == size || (cls[b[e]] & C_AFTER));
        if (!token) {
            for (Py_ssize_t j = s; j < e; j++) m[mlen++] = b[j];
            continue;
        }
        if (o->n == o->cap && grow(o) < 0) return -1;
        char integer;
        int r = read_token(b + s, e - s, &o->v[o->n], &integer);
        if (r <= 0) return r;
        if (o->positions) {
            o->s[o->n] = s;
            o->e[o->n] = e;
            o->integer[o->n] = integer;
        }
        o->n++;
        m[mlen++] = MARK;
    }
    o->mlen = mlen;
    o->newlines = newlines;
    return 1;
}

/* A bytearray holding a copy of `n` bytes at `p`. */
static PyObject *writable(const void *p, Py_ssize_t n)
{
    return PyByteArray_FromStringAndSize(n ? p : "", n);
}

static void release(Out *o)
{
    PyMem_Free(o->masked);
    for (int k = 0; k < 4; k++) Py_CLEAR(o->columns[k]);
    PyMem_Free(o->items.at);
    PyMem_Free(o->items.cut);
    PyMem_Free(o->items.line);
}

/* The tokens of b[0:size] into `o` (and, when o->head is set, where items start);
 * 1 done, else <= 0 with an error set (a ValueError: outside what the fast path reads). */
static int tokens(const unsigned char *b, Py_ssize_t size, Out *o, int *with_exp)
{
    o->masked = PyMem_Malloc(size ? size : 1);
    if (o->masked == NULL) { PyErr_NoMemory(); return -1; }
    *with_exp = 0;
    int r = runs(b, size, 0, o);
    if (r == 2) {
        *with_exp = 1;
        r = runs(b, size, 1, o);
    }
    if (r == 0) PyErr_SetString(PyExc_ValueError, "a number outside JSON's grammar");
    if (o->n == 0) *with_exp = 0;
    return r;
}

/* (starts, ends, exponents, values, integer): bytearrays, so numpy arrays on them can be
 * written. */
static PyObject *token_tuple(Out *o, int with_exp)
{
    PyObject *out[4];
    for (int k = 0; k < 4; k++) {
        if (o->columns[k] == NULL) {
            out[k] = o->positions || k == 2 ? PyByteArray_FromStringAndSize(NULL, 0)
                                            : Py_NewRef(Py_None);
        } else if (PyByteArray_Resize(o->columns[k], o->n * WIDTH[k]) < 0) {
            out[k] = NULL;                /* columns[k] is released with the rest */
        } else {
            out[k] = o->columns[k];
            o->columns[k] = NULL;
        }
        if (out[k] == NULL) {
            for (int j = 0; j < k; j++) Py_DECREF(out[j]);
            return NULL;
        }
    }
    return Py_BuildValue("(NNNNN)", out[0], out[1], PyBool_FromLong(with_exp), out[2], out[3]);
}

static PyObject *scan(PyObject *self, PyObject *arg)
{
    Py_buffer view;
    if (PyObject_GetBuffer(arg, &view, PyBUF_SIMPLE) < 0) return NULL;
    PyObject *result = NULL, *found = NULL;
    Out o = {0};
    int with_exp;
    o.positions = 1;
    if (tokens(view.buf, view.len, &o, &with_exp) > 0
            && (found = token_tuple(&o, with_exp)) != NULL)
        result = Py_BuildValue("(NO)", PyBytes_FromStringAndSize(o.masked, o.mlen), found);
    Py_XDECREF(found);
    release(&o);
    PyBuffer_Release(&view);
    return result;
}

/* Each item's skeleton (masked[a:b]) as an id, the distinct ones in `kinds` in the order
 * they first come: an open-addressing table of ids, keyed by the skeleton's bytes. */
static int intern(const char *m, const int64_t *a, const int64_t *b, Py_ssize_t n,
                  int64_t *group, PyObject *kinds)
{
    Py_ssize_t size = 64;
    while (size < 2 * n) size *= 2;
    int64_t *slot = PyMem_Malloc(size * sizeof *slot);     /* an item holding each id */
    uint64_t *hash = PyMem_Malloc(size * sizeof *hash);
    if (!slot || !hash) { PyMem_Free(slot); PyMem_Free(hash); PyErr_NoMemory(); return -1; }
    for (Py_ssize_t k = 0; k < size; k++) slot[k] = -1;
    int64_t next = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        uint64_t h = 1469598103934665603ULL ^ (uint64_t)(b[i] - a[i]);
        int64_t j = a[i];
        for (; j + 8 <= b[i]; j += 8) {                       /* FNV-1a, a word at a time */
            uint64_t w;
            memcpy(&w, m + j, 8);
            h = (h ^ w) * 1099511628211ULL;
            h ^= h >> 29;
        }
        for (; j < b[i]; j++) h = (h ^ (unsigned char)m[j]) * 1099511628211ULL;
        Py_ssize_t k = h & (size - 1);
        while (slot[k] >= 0) {
            int64_t o = slot[k];
            if (hash[k] == h && b[o] - a[o] == b[i] - a[i]
                    && memcmp(m + a[o], m + a[i], b[i] - a[i]) == 0)
                break;
            k = (k + 1) & (size - 1);
        }
        if (slot[k] < 0) {
            slot[k] = i;
            hash[k] = h;
            group[i] = next++;
            PyObject *kind = PyBytes_FromStringAndSize(m + a[i], b[i] - a[i]);
            if (kind == NULL || PyList_Append(kinds, kind) < 0) {
                Py_XDECREF(kind);
                PyMem_Free(slot);
                PyMem_Free(hash);
                return -1;
            }
            Py_DECREF(kind);
        } else {
            group[i] = group[slot[k]];
        }
    }
    PyMem_Free(slot);
    PyMem_Free(hash);
    return 0;
}

static PyObject *items(PyObject *self, PyObject *args)
{
    Py_buffer view, head;
    int positions = 1;
    if (!PyArg_ParseTuple(args, "y*y*|p", &view, &head, &positions)) return NULL;
    PyObject *result = NULL, *found = NULL, *kinds = NULL;
    int64_t *a = NULL, *b = NULL, *group = NULL, *starts = NULL, *lines = NULL;
    Out o = {0};
    int with_exp;
    if (head.len < 1 || ((const char *)head.buf)[0] != '\n') {
        PyErr_SetString(PyExc_ValueError, "a head starts with a newline");
        goto done;
    }
    o.head = head.buf;
    o.head_len = head.len;
    o.positions = positions;
    if (tokens(view.buf, view.len, &o, &with_exp) <= 0) goto done;
    Py_ssize_t n = o.items.n + 1;
    a = PyMem_Malloc(n * sizeof *a);
    b = PyMem_Malloc(n * sizeof *b);
    group = PyMem_Malloc(n * sizeof *group);
    starts = PyMem_Malloc(n * sizeof *starts);
    lines = PyMem_Malloc(n * sizeof *lines);
    if (!a || !b || !group || !starts || !lines) { PyErr_NoMemory(); goto done; }
    starts[0] = lines[0] = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        a[i] = i ? o.items.cut[i - 1] + head.len : head.len - 1;   /* the first: after its `- ` */
        b[i] = i < n - 1 ? o.items.cut[i] : o.mlen;
        if (i) {
            starts[i] = o.items.at[i - 1];
            lines[i] = o.items.line[i - 1];
        }
    }
    if (o.mlen && o.masked[o.mlen - 1] == '\n' && b[n - 1] > a[n - 1]) b[n - 1]--;
    for (Py_ssize_t i = 0; i < n; i++)      /* a head that a token ran into: no skeleton */
        if (a[i] > b[i]) a[i] = b[i];
    kinds = PyList_New(0);
    if (kinds == NULL || intern(o.masked, a, b, n, group, kinds) < 0) goto done;
    if ((found = token_tuple(&o, with_exp)) == NULL) goto done;
    result = Py_BuildValue("(ONNNnO)", kinds, writable(group, n * sizeof(int64_t)),
                           writable(starts, n * sizeof(int64_t)),
                           writable(lines, n * sizeof(int64_t)), o.newlines, found);
done:
    Py_XDECREF(found);
    Py_XDECREF(kinds);
    PyMem_Free(a);
    PyMem_Free(b);
    PyMem_Free(group);
    PyMem_Free(starts);
    PyMem_Free(lines);
    release(&o);
    PyBuffer_Release(&view);
    PyBuffer_Release(&head);
    return result;
}

/* How many times `head` (a newline first) stands in b[start:end]. */
static PyObject *count_heads(PyObject *self, PyObject *args)
{
    Py_buffer view, head;
    Py_ssize_t start, end, count = 0;
    if (!PyArg_ParseTuple(args, "y*nny*", &view, &start, &end, &head)) return NULL;
    const char *b = view.buf, *h = head.buf;
    if (start < 0) start = 0;
    if (end > view.len) end = view.len;
    if (head.len >= 1 && h[0] == '\n') {
        const char *p = b + start, *stop = b + end;
        while (p < stop && (p = memchr(p, '\n', stop - p)) != NULL) {
            if (stop - p >= head.len && memcmp(p + 1, h + 1, head.len - 1) == 0) {
                count++;
                p += head.len;
            } else {
                p++;
            }
        }
    }
    PyBuffer_Release(&view);
    PyBuffer_Release(&head);
    return PyLong_FromSsize_t(count);
}

/* Whether b[i:] starts with `n` spaces and then `tail` (of `m` bytes). */
static int spaces_then(const char *b, Py_ssize_t size, Py_ssize_t i, Py_ssize_t n,
                       const char *tail, Py_ssize_t m)
{
    if (size - i < n + m) return 0;
    for (Py_ssize_t k = 0; k < n; k++)
        if (b[i + k] != ' ') return 0;
    return memcmp(b + i + n, tail, m) == 0;
}

/* The end of a block list whose items stand at `indent`, from `start`: the first line
 * after a newline that is no item (`- ` at the indent), no line indented deeper, and not
 * blank, or the text's end (literal_text._region's regex, a line at a time). */
static PyObject *region_end(PyObject *self, PyObject *args)
{
    Py_buffer view;
    Py_ssize_t start, indent;
    if (!PyArg_ParseTuple(args, "y*nn", &view, &start, &indent)) return NULL;
    const char *b = view.buf;
    Py_ssize_t size = view.len, end = size;
    const char *p = b + (start < 0 ? 0 : start < size ? start : size);
    while ((p = memchr(p, '\n', b + size - p)) != NULL) {
        Py_ssize_t i = p - b + 1, j = i;
        if (spaces_then(b, size, i, indent, "- ", 2) || spaces_then(b, size, i, indent + 1, "", 0)) {
            p++;
            continue;
        }
        while (j < size && b[j] == ' ') j++;
        if (j == size || b[j] == '\n') {          /* blank, or spaces to the end */
            p++;
            continue;
        }
        end = i;
        break;
    }
    PyBuffer_Release(&view);
    return PyLong_FromSsize_t(end);
}

/* value_scan's line shapes of a chunk of text (value_scan._shapes(_classes(chunk))): each
 * byte's class (`x` a scalar character, `-` a block entry: a dash before a blank or a
 * newline, ` \n:,[]{}` themselves, `?` anything else), the line holding the first run of
 * more than `longest` scalar characters cut to `?` up to it, a final newline added, and
 * every run of `x` shortened to one. */
static PyObject *line_shapes(PyObject *self, PyObject *args)
{
    Py_buffer view;
    Py_ssize_t longest;
    if (!PyArg_ParseTuple(args, "y*n", &view, &longest)) return NULL;
    static unsigned char table[256];
    if (!table[0]) {
        memset(table, '?', 256);
        for (const char *p = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._+-"; *p; p++)
            table[(unsigned char)*p] = 'x';
        for (const char *p = " \n:,[]{}"; *p; p++) table[(unsigned char)*p] = *p;
    }
    const unsigned char *b = view.buf;
    Py_ssize_t size = view.len;
    PyObject *out = PyBytes_FromStringAndSize(NULL, size + 2);
    if (out == NULL) { PyBuffer_Release(&view); return NULL; }
    char *o = PyBytes_AS_STRING(out);
    Py_ssize_t n = 0, line = 0, run = 0;     /* line: where the current line's shape starts */
    int cut = 0;
    char last = 0;
    for (Py_ssize_t i = 0; i < size; i++) {
        unsigned char c = b[i];
        char k = (char)table[c];
        if (c == '-' && (i + 1 == size || b[i + 1] == ' ' || b[i + 1] == '\n')) k = '-';
        if (k != 'x') {
            run = 0;
            o[n++] = last = k;
            if (c == '\n') line = n;
            continue;
        }
        if (++run > longest && !cut) {          /* the first long run cuts its line */
            cut = 1;
            n = line;
            o[n++] = '?';
            o[n++] = last = 'x';
            continue;
        }
        if (last != 'x') o[n++] = last = 'x';
    }
    if (size == 0 || b[size - 1] != '\n') o[n++] = '\n';
    PyBuffer_Release(&view);
    if (_PyBytes_Resize(&out, n) < 0) return NULL;
    return out;
}

static PyMethodDef methods[] = {
    {"line_shapes", line_shapes, METH_VARARGS,
     "line_shapes(chunk, longest) -> value_scan's shapes of the chunk's lines."},
    {"count_heads", count_heads, METH_VARARGS,
     "count_heads(data, start, end, head) -> how many times head stands in data[start:end]."},
    {"region_end", region_end, METH_VARARGS,
     "region_end(data, start, indent) -> where the block list of items at `indent` that "
     "starts at `start` ends."},
    {"scan", scan, METH_O,
     "scan(raw) -> (masked, (starts, ends, exponents, values, integer)): the number tokens "
     "of ASCII text, read; ValueError outside the fast path's subset."},
    {"items", items, METH_VARARGS,
     "items(raw, head, positions=True) -> (skeletons, group, starts, lines, newlines, "
     "tokens): a list's "
     "items cut at each `head` (a newline, the indent, `- `), their distinct skeletons "
     "in the order they come, each item's skeleton id, start and line (newlines before "
     "it), the text's newlines, and scan's tokens (without positions: their starts, ends "
     "and integer flags None)."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_scan",
                                    "The literal path's number tokens, in C.", -1, methods};

PyMODINIT_FUNC PyInit__scan(void)
{
    init_classes();
    return PyModule_Create(&module);
}
