/* The SDL rows of a literal run, written in one pass (gencompile.backends._sdl_rows).

laid_out(columns, start, stop, codes, lead, fixed, line, one, block, trim) gives the text
that backends/pov.py:_laid_out gives with numpy and Python's `%`: rows start..stop of the
columns (a tuple of 1-D float64 buffers of any stride, cleaned as pov._chunk cleans them),
each written in form `one` when its width (fixed + the lengths of its cells after the
first `lead`) is at most `line`, else in form `block`; with `trim`, without the text's
last newline.
A form is a tuple of width + 1 literal pieces around its holes. `codes` (bytes, one per
column) is each column's spec: 'g' "%.8g", 'd' "%d", 'r' "%s" (a float's repr). It gives
None where Python's `%` would raise (%d of nan or inf), so that the Python path raises
the same error.
*/
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <string.h>

static const double TENS[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11};
static const char PAIRS[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* Python's "%.8g" % x, into out (at least 32 bytes); its length. */
static int
g8_slow(double x, char *out)
{
    char *s = PyOS_double_to_string(x, 'g', 8, 0, NULL);
    if (s == NULL)
        return -1;
    size_t n = strlen(s);
    memcpy(out, s, n);
    PyMem_Free(s);
    return (int)n;
}

/* Python's "%.8g" % x. For 1e-4 <= |x| < 1e8 the 8 digits are y = |x| * 10**(7 - e) (e the
   decimal exponent), one correctly rounded multiplication by an exact power of ten: y is
   on the same side of each half as the exact product (the halves are doubles), so y
   rounded is the correctly rounded digits when y is not (within 1e-6 of) a half. The rest
   (zero, halves, exponent forms, nan, inf) as Python writes them. */
static int
g8(double x, char *out)
{
    double a = fabs(x);
    if (!(a >= 1e-4 && a < 1e8))
        return g8_slow(x, out);
    int e;                               /* the decimal exponent */
    if (a >= 1.0) {
        if (a >= 1e4)
            e = a >= 1e6 ? (a >= 1e7 ? 7 : 6) : (a >= 1e5 ? 5 : 4);
        else
            e = a >= 1e2 ? (a >= 1e3 ? 3 : 2) : (a >= 1e1 ? 1 : 0);
    } else {
        e = a >= 1e-2 ? (a >= 1e-1 ? -1 : -2) : (a >= 1e-3 ? -3 : -4);
    }
    double y = a * TENS[7 - e];
    /* outside: a is a double 1e-k just below 10**-k, or y rounded up to 1e8 */
    if (!(y >= 1e7 && y < 1e8))
        return g8_slow(x, out);
    long m = (long)y;
    double frac = y - (double)m;
    if (fabs(frac - 0.5) <= 1e-6)
        return g8_slow(x, out);
    m += frac > 0.5;
    if (m >= 100000000) {                /* 99999999.7 rounds to 1e8: one digit more */
        m = 10000000;
        if (++e > 7) return g8_slow(x, out);
    }
    char d[8];
    int hi = (int)(m / 10000), lo = (int)(m % 10000);
    memcpy(d, PAIRS + 2 * (hi / 100), 2);
    memcpy(d + 2, PAIRS + 2 * (hi % 100), 2);
    memcpy(d + 4, PAIRS + 2 * (lo / 100), 2);
    memcpy(d + 6, PAIRS + 2 * (lo % 100), 2);
    int nd = 8;                          /* %g drops the trailing zeros */
    while (nd > 1 && d[nd - 1] == '0')
        nd--;
    char *p = out;
    if (x < 0)
        *p++ = '-';
    if (e >= 0) {
        memcpy(p, d, (size_t)e + 1);
        p += e + 1;
        if (nd > e + 1) {
            *p++ = '.';
            memcpy(p, d + e + 1, (size_t)(nd - e - 1));
            p += nd - e - 1;
        }
    } else {
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -e - 1; i++)
            *p++ = '0';
        memcpy(p, d, (size_t)nd);
        p += nd;
    }
    return (int)(p - out);
}

/* A growing byte buffer. */
typedef struct {
    char *data;
    Py_ssize_t len, cap;
} Buffer;

static int
reserve(Buffer *b, Py_ssize_t more)
{
    if (b->len + more <= b->cap)
        return 0;
    Py_ssize_t cap = b->cap ? b->cap : 4096;
    while (cap < b->len + more)
        cap *= 2;
    char *data = PyMem_Realloc(b->data, (size_t)cap);
    if (data == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    b->data = data;
    b->cap = cap;
    return 0;
}

/* Python's "%d" % x into b: 0, 1 when Python would raise (nan, inf), -1 on an error. */
static int
put_int(Buffer *b, double x)
{
    if (!isfinite(x))
        return 1;
    if (fabs(x) < 9e18) {
        if (reserve(b, 24) < 0)
            return -1;
        long long v = (long long)x;           /* int(x): toward zero */
        unsigned long long u = v < 0 ? 0ULL - (unsigned long long)v : (unsigned long long)v;
        char digits[24];
        int n = 0;
        do {
            digits[n++] = (char)('0' + u % 10);
            u /= 10;
        } while (u);
        char *p = b->data + b->len;
        if (v < 0)
            *p++ = '-';
        while (n)
            *p++ = digits[--n];
        b->len = p - b->data;
        return 0;
    }
    PyObject *n = PyLong_FromDouble(x);
    if (n == NULL)
        return -1;
    PyObject *s = PyObject_Str(n);
    Py_DECREF(n);
    if (s == NULL)
        return -1;
    Py_ssize_t len;
    const char *text = PyUnicode_AsUTF8AndSize(s, &len);
    if (text == NULL || reserve(b, len) < 0) {
        Py_DECREF(s);
        return -1;
    }
    memcpy(b->data + b->len, text, (size_t)len);
    b->len += len;
    Py_DECREF(s);
    return 0;
}

/* repr(x) into b. */
static int
put_repr(Buffer *b, double x)
{
    char *s = PyOS_double_to_string(x, 'r', 0, Py_DTSF_ADD_DOT_0, NULL);
    if (s == NULL)
        return -1;
    size_t n = strlen(s);
    if (reserve(b, (Py_ssize_t)n) < 0) {
        PyMem_Free(s);
        return -1;
    }
    memcpy(b->data + b->len, s, n);
    b->len += (Py_ssize_t)n;
    PyMem_Free(s);
    return 0;
}

/* The pieces of a form: their UTF-8 text and lengths; 0, or -1 (an error set). */
static int
form_pieces(PyObject *form, Py_ssize_t count, const char **text, Py_ssize_t *len, int *ascii)
{
    if (!PyTuple_Check(form) || PyTuple_GET_SIZE(form) != count) {
        PyErr_SetString(PyExc_ValueError, "a form must be a tuple of width + 1 str");
        return -1;
    }
    for (Py_ssize_t i = 0; i < count; i++) {
        PyObject *s = PyTuple_GET_ITEM(form, i);
        if (!PyUnicode_Check(s)) {
            PyErr_SetString(PyExc_TypeError, "a form's pieces must be str");
            return -1;
        }
        if (!PyUnicode_IS_ASCII(s))
            *ascii = 0;
        text[i] = PyUnicode_AsUTF8AndSize(s, &len[i]);
        if (text[i] == NULL)
            return -1;
    }
    return 0;
}

/* The text being written: an ASCII str itself when every piece is ASCII (handed out
   without a copy), else UTF-8 bytes decoded at the end. */
typedef struct {
    PyObject *str;
    Buffer bytes;
    int ascii;
} Text;

static char *
text_room(Text *t, Py_ssize_t more)
{
    Buffer *b = &t->bytes;
    if (!t->ascii) {
        if (reserve(b, more) < 0)
            return NULL;
        return b->data + b->len;
    }
    if (b->len + more > b->cap) {
        Py_ssize_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + more)
            cap *= 2;
        if (t->str == NULL ? (t->str = PyUnicode_New(cap, 127)) == NULL
                           : PyUnicode_Resize(&t->str, cap) < 0)
            return NULL;
        b->data = (char *)PyUnicode_1BYTE_DATA(t->str);
        b->cap = cap;
    }
    return b->data + b->len;
}

static PyObject *
text_done(Text *t)
{
    if (!t->ascii)
        return PyUnicode_DecodeUTF8(t->bytes.data ? t->bytes.data : "", t->bytes.len, "strict");
    if (t->str == NULL)
        return PyUnicode_New(0, 127);
    if (PyUnicode_Resize(&t->str, t->bytes.len) < 0)
        return NULL;
    PyObject *out = t->str;
    t->str = NULL;
    return out;
}

static PyObject *
laid_out(PyObject *self, PyObject *args)
{
    PyObject *columns, *one, *block;
    const char *codes;
    Py_ssize_t ncodes, start, stop, lead, fixed, line;
    int trim;
    if (!PyArg_ParseTuple(args, "O!nny#nnnO!O!p", &PyTuple_Type, &columns, &start, &stop,
                          &codes, &ncodes, &lead, &fixed, &line, &PyTuple_Type, &one,
                          &PyTuple_Type, &block, &trim))
        return NULL;
    Py_ssize_t width = PyTuple_GET_SIZE(columns), opened = 0;
    PyObject *result = NULL;
    const char **text = NULL, **base = NULL;
    Py_ssize_t *lens = NULL, *ends = NULL, *step = NULL;
    Py_buffer *views = NULL;
    Buffer cells = {NULL, 0, 0};
    Text out = {NULL, {NULL, 0, 0}, 1};
    if (width != ncodes || lead < 0 || lead > width || start < 0 || stop < start) {
        PyErr_SetString(PyExc_ValueError, "one code per column, 0 <= lead <= columns, "
                        "0 <= start <= stop");
        return NULL;
    }
    for (Py_ssize_t j = 0; j < width; j++) {
        if (codes[j] != 'g' && codes[j] != 'd' && codes[j] != 'r') {
            PyErr_SetString(PyExc_ValueError, "a code must be one of g, d, r");
            return NULL;
        }
    }
    text = PyMem_Malloc(sizeof(*text) * 2 * (size_t)(width + 1));
    lens = PyMem_Malloc(sizeof(*lens) * 2 * (size_t)(width + 1));
    ends = PyMem_Malloc(sizeof(*ends) * (size_t)(width + 1));
    base = PyMem_Malloc(sizeof(*base) * (size_t)(width + 1));
    step = PyMem_Malloc(sizeof(*step) * (size_t)(width + 1));
    views = PyMem_Malloc(sizeof(*views) * (size_t)(width + 1));
    if (!text || !lens || !ends || !base || !step || !views) {
        PyErr_NoMemory();
        goto done;
    }
    for (; opened < width; opened++) {          /* each column: a 1-D float64 buffer */
        Py_buffer *v = &views[opened];
        if (PyObject_GetBuffer(PyTuple_GET_ITEM(columns, opened), v,
                               PyBUF_STRIDES | PyBUF_FORMAT) < 0)
            goto done;
        if (v->ndim != 1 || v->itemsize != 8 || v->format == NULL
                || strcmp(v->format, "d") != 0 || v->shape[0] < stop) {
            PyBuffer_Release(v);
            PyErr_SetString(PyExc_ValueError, "a column must be a 1-D float64 buffer of at "
                            "least `stop` values");
            goto done;
        }
        step[opened] = v->strides[0];
        base[opened] = (const char *)v->buf + start * v->strides[0];
    }
    if (form_pieces(one, width + 1, text, lens, &out.ascii) < 0
            || form_pieces(block, width + 1, text + width + 1, lens + width + 1, &out.ascii) < 0)
        goto done;
    Py_ssize_t literal = 0;                  /* the longer form's literal text */
    for (int f = 0; f < 2; f++) {
        Py_ssize_t sum = 0;
        for (Py_ssize_t i = 0; i <= width; i++)
            sum += lens[f * (width + 1) + i];
        if (sum > literal)
            literal = sum;
    }
    Py_ssize_t rows = stop - start;
    if (text_room(&out, rows * (literal + 10 * width) + 1) == NULL)
        goto done;
    for (Py_ssize_t r = 0; r < rows; r++) {
        cells.len = 0;
        ends[0] = 0;
        for (Py_ssize_t j = 0; j < width; j++) {
            double x = *(const double *)(base[j] + r * step[j]);
            x = fabs(x) < 1e-12 ? 0.0 : x + 0.0;      /* _clean's: no tiny noise, no -0 */
            int status = 0;
            if (codes[j] == 'g') {
                if (reserve(&cells, 32) < 0)
                    goto done;
                int n = g8(x, cells.data + cells.len);
                if (n < 0)
                    goto done;
                cells.len += n;
            } else if (codes[j] == 'd') {
                status = put_int(&cells, x);
            } else {
                status = put_repr(&cells, x);
            }
            if (status < 0)
                goto done;
            if (status > 0) {                /* Python raises here: its path says how */
                result = Py_NewRef(Py_None);
                goto done;
            }
            ends[j + 1] = cells.len;
        }
        Py_ssize_t wide = fixed + cells.len - ends[lead];
        Py_ssize_t form = wide > line ? width + 1 : 0;
        char *p = text_room(&out, literal + cells.len);
        if (p == NULL)
            goto done;
        for (Py_ssize_t j = 0; j < width; j++) {
            memcpy(p, text[form + j], (size_t)lens[form + j]);
            p += lens[form + j];
            memcpy(p, cells.data + ends[j], (size_t)(ends[j + 1] - ends[j]));
            p += ends[j + 1] - ends[j];
        }
        memcpy(p, text[form + width], (size_t)lens[form + width]);
        p += lens[form + width];
        out.bytes.len = p - out.bytes.data;
    }
    if (trim && out.bytes.len > 0 && out.bytes.data[out.bytes.len - 1] == '\n')
        out.bytes.len--;
    result = text_done(&out);
done:
    for (Py_ssize_t j = 0; j < opened; j++)
        PyBuffer_Release(&views[j]);
    PyMem_Free(views);
    PyMem_Free(text);
    PyMem_Free(lens);
    PyMem_Free(ends);
    PyMem_Free(base);
    PyMem_Free(step);
    Py_XDECREF(out.str);
    if (!out.ascii)
        PyMem_Free(out.bytes.data);
    PyMem_Free(cells.data);
    return result;
}

/* "%.8g" % x, for the tests of the fast path against Python's. */
static PyObject *
g8_str(PyObject *self, PyObject *arg)
{
    double x = PyFloat_AsDouble(arg);
    if (x == -1.0 && PyErr_Occurred())
        return NULL;
    char buf[32];
    int n = g8(x, buf);
    if (n < 0)
        return NULL;
    return PyUnicode_FromStringAndSize(buf, n);
}

/* "\n".join("%.8g" % x for x in a float64 buffer) + "\n", for the tests of millions of
   doubles at a time. */
static PyObject *
g8_lines(PyObject *self, PyObject *arg)
{
    Py_buffer view;
    if (PyObject_GetBuffer(arg, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0)
        return NULL;
    PyObject *result = NULL;
    Buffer out = {NULL, 0, 0};
    if (view.itemsize != 8 || view.format == NULL || strcmp(view.format, "d") != 0) {
        PyErr_SetString(PyExc_ValueError, "a C-contiguous float64 buffer is needed");
        goto done;
    }
    Py_ssize_t count = view.len / 8;
    const double *v = (const double *)view.buf;
    for (Py_ssize_t i = 0; i < count; i++) {
        if (reserve(&out, 33) < 0)
            goto done;
        int n = g8(v[i], out.data + out.len);
        if (n < 0)
            goto done;
        out.len += n;
        out.data[out.len++] = '\n';
    }
    result = PyUnicode_DecodeASCII(out.data ? out.data : "", out.len, "strict");
done:
    PyBuffer_Release(&view);
    PyMem_Free(out.data);
    return result;
}

static PyMethodDef methods[] = {
    {"laid_out", laid_out, METH_VARARGS,
     "laid_out(columns, start, stop, codes, lead, fixed, line, one, block, trim): rows "
     "start..stop of a literal run as SDL text (without its last newline with trim), or "
     "None where Python's % would raise."},
    {"g8", g8_str, METH_O, "g8(x): \"%.8g\" % x."},
    {"g8_lines", g8_lines, METH_O, "g8_lines(a): one \"%.8g\" line per float64 of a."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_sdl_rows",
                                    "The SDL rows of a literal run, in one pass.", -1, methods};

PyMODINIT_FUNC
PyInit__sdl_rows(void)
{
    return PyModule_Create(&module);
}
