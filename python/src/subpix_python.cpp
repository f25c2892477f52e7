// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The subpix Python package: the module's API with the names, argument order, defaults, keyword
// names and return conventions of OpenCV's cv2 bindings, over a private, statically linked OpenCV
// (no symbol of it is visible outside this extension, so it loads beside any cv2).
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/subpix.hpp>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <string>
#include <vector>

namespace nb = nanobind;
using namespace nb::literals;

namespace subpix_py {

//! numpy, imported on first use (the package imports without it until an array is converted)
static nb::object numpy()
{
    // (a reference kept to the end of the process: a static nb::object would be released after
    // the interpreter's finalisation)
    static PyObject* np = nullptr;
    if (!np) np = nb::module_::import_("numpy").release().ptr();
    return nb::borrow(np);
}

/** An array argument as cv2 converts it (OpenCV's modules/python/src2/cv2_convert.cpp):
 - None is an empty matrix;
 - anything numpy.asarray accepts, of dtype uint8 / int8 / uint16 / int16 / int32 / float32 /
   float64 (bool as uint8);
 - a 3-D array (rows, cols, cn) with cn <= CV_CN_MAX is a cn-channel matrix, a 2-D one a
   1-channel one, a 1-D one a column;
 - memory is shared when the elements of a row are contiguous and rows are evenly spaced
   (slices of rows and columns included), else copied. */
struct Array
{
    nb::object owner;          //!< the numpy array the matrix views (or the copy made of the argument)
    cv::Mat mat;
    bool shared = false;       //!< mat views the caller's own array (results are written into it)
    bool writable = false;
    const uchar* data0 = nullptr;
    std::string error;         //!< why the argument is no array (raised as TypeError by checked())
};

//! the depth of a buffer's element format (struct module syntax: "B", "<f", "=H"), -1 if none
static int depthOf(const char* format, Py_ssize_t itemsize, std::string& why)
{
    const char* f = format ? format : "B";
    if (*f == '>' || *f == '!') { why = "big-endian arrays are not supported"; return -1; }
    if (*f == '@' || *f == '=' || *f == '<') f++;
    if (f[0] && !f[1])
    {
        switch (f[0])
        {
        case 'B': case '?': if (itemsize == 1) return CV_8U; break;  // (bool as uint8, as cv2)
        case 'b': if (itemsize == 1) return CV_8S; break;
        case 'H': if (itemsize == 2) return CV_16U; break;
        case 'h': if (itemsize == 2) return CV_16S; break;
        case 'i': case 'l': case 'q': if (itemsize == 4) return CV_32S; break;
        case 'f': if (itemsize == 4) return CV_32F; break;
        case 'd': if (itemsize == 8) return CV_64F; break;
        default: break;
        }
    }
    why = std::string("unsupported element type '") + format + "' of " + std::to_string(itemsize)
        + " bytes (uint8, int8, uint16, int16, int32, float32 or float64)";
    return -1;
}

//! a buffer view of an object, released when it goes
struct BufferView
{
    Py_buffer v;
    bool ok = false;
    explicit BufferView(nb::handle o) { ok = PyObject_GetBuffer(o.ptr(), &v, PyBUF_RECORDS_RO) == 0; if (!ok) PyErr_Clear(); }
    ~BufferView() { if (ok) PyBuffer_Release(&v); }
    BufferView(const BufferView&) = delete;
    BufferView& operator=(const BufferView&) = delete;
};

//! converts obj; false when it is no array of a supported type and shape (why says why)
static bool toArray(nb::handle obj, Array& out, std::string& why)
{
    out = Array();
    if (obj.is_none()) return true;
    if (PyFloat_Check(obj.ptr()) || PyLong_Check(obj.ptr()))
    {
        // a number: as cv2, a 4x1 CV_64F matrix (the value, then zeros)
        double v = nb::cast<double>(obj);
        out.mat = cv::Mat::zeros(4, 1, CV_64F);
        out.mat.at<double>(0) = v;
        out.data0 = out.mat.data;
        return true;
    }
    // an array (a buffer: numpy's arrays are, and are read through it without a copy), or what
    // numpy.asarray makes of the object (lists, tuples, array-likes: a copy)
    nb::object a = nb::borrow(obj);
    bool copied = false;
    if (!PyObject_CheckBuffer(obj.ptr()) || PyBytes_Check(obj.ptr()) || PyByteArray_Check(obj.ptr()))
    {
        try { a = numpy().attr("asarray")(obj); }
        catch (const nb::python_error& e) { why = e.what(); return false; }
        copied = true;
    }
    for (int attempt = 0; attempt < 2; attempt++)
    {
        BufferView view(a);
        if (!view.ok) { why = "not an array of numbers (no buffer)"; return false; }
        const Py_buffer& v = view.v;
        int depth = depthOf(v.format, v.itemsize, why);
        if (depth < 0) return false;
        int ndim = v.ndim;
        if (ndim > 3) { why = "more than 3 dimensions"; return false; }
        int64_t dims[3] = {1, 1, 1}, strides[3] = {0, 0, 0};
        const int64_t esz = (int64_t)v.itemsize;
        for (int i = 0; i < ndim; i++) { dims[i] = (int64_t)v.shape[i]; strides[i] = (int64_t)v.strides[i]; }
        // channels: the third dimension; the elements of a row (and its channels) must be contiguous
        int cn = 1;
        if (ndim == 3)
        {
            if (dims[2] < 1 || dims[2] > CV_CN_MAX) { why = "the third dimension (channels) must be 1.." + std::to_string(CV_CN_MAX); return false; }
            cn = (int)dims[2];
        }
        const int64_t rows = ndim >= 1 ? dims[0] : 1, cols = ndim >= 2 ? dims[1] : 1;
        bool rowContiguous = true;
        if (ndim == 3 && dims[2] > 1 && strides[2] != esz) rowContiguous = false;
        if (ndim >= 2 && dims[1] > 1 && strides[1] != esz * cn) rowContiguous = false;
        if (ndim == 1 && dims[0] > 1 && strides[0] != esz) rowContiguous = false;
        const int64_t rowStep = ndim >= 2 ? strides[0] : esz;
        if (ndim >= 2 && rows > 1 && rowStep < cols * cn * esz) rowContiguous = false;
        if (!rowContiguous)
        {
            if (attempt == 1) { why = "not a contiguous array"; return false; }
            a = numpy().attr("ascontiguousarray")(a);
            copied = true;
            continue;
        }
        int type = CV_MAKETYPE(depth, cn);
        if (rows == 0 || cols == 0) out.mat = cv::Mat((int)rows, (int)cols, type);
        else out.mat = cv::Mat((int)rows, (int)cols, type, v.buf, ndim >= 2 ? (size_t)rowStep : (size_t)cv::Mat::AUTO_STEP);
        // (the view is released here; the array, kept in owner, keeps its memory: numpy does not
        // resize an array another object refers to)
        out.owner = a;
        out.shared = !copied;
        out.writable = !v.readonly;
        out.data0 = out.mat.data;
        return true;
    }
    return false;
}

//! a new numpy array viewing (and keeping) the matrix's data; None for an empty matrix (as cv2)
static nb::object fromMat(const cv::Mat& m)
{
    if (m.empty()) return nb::none();
    CV_Assert(m.dims == 2);
    nb::dlpack::dtype dt;
    switch (m.depth())
    {
    case CV_8U:  dt = nb::dtype<uint8_t>(); break;
    case CV_8S:  dt = nb::dtype<int8_t>(); break;
    case CV_16U: dt = nb::dtype<uint16_t>(); break;
    case CV_16S: dt = nb::dtype<int16_t>(); break;
    case CV_32S: dt = nb::dtype<int32_t>(); break;
    case CV_32F: dt = nb::dtype<float>(); break;
    case CV_64F: dt = nb::dtype<double>(); break;
    default: CV_Error(cv::Error::StsUnsupportedFormat, "unsupported matrix depth for numpy");
    }
    // (a matrix viewing memory it does not own, such as a converted argument's, is copied: the
    // array returned must own what it views)
    cv::Mat* keep = new cv::Mat(m.u ? m : m.clone());
    nb::capsule owner(keep, [](void* p) noexcept { delete static_cast<cv::Mat*>(p); });
    const cv::Mat& k = *keep;
    int cn = k.channels();
    size_t shape[3] = {(size_t)k.rows, (size_t)k.cols, (size_t)cn};
    int64_t strides[3] = {(int64_t)(k.step[0] / k.elemSize1()), (int64_t)cn, 1};
    nb::ndarray<nb::numpy> arr(k.data, cn > 1 ? 3 : 2, shape, owner, strides, dt);
    return arr.cast();
}

//! an output (or input-output) argument after the call: the caller's own array when the result was
//! written into it, else a new array (cv2's convention)
static nb::object result(const Array& a)
{
    if (a.shared && a.writable && a.mat.data == a.data0 && !a.mat.empty()) return a.owner;
    return fromMat(a.mat);
}

//! an output argument: the caller's array is written into only when it is shared and writable
static cv::Mat& outputMat(Array& a)
{
    if (a.shared && !a.writable)
    {
        a.mat = a.mat.clone();
        a.shared = false;
    }
    return a.mat;
}

//! A numpy array returned (cv2's return values: arrays, None for an empty one)
struct Out
{
    nb::object obj;
};

}  // namespace subpix_py

// ---- type casters: arrays and OpenCV's small value types from Python objects, as cv2 takes them
namespace nanobind { namespace detail {

template <> struct type_caster<subpix_py::Array>
{
    NB_TYPE_CASTER(subpix_py::Array, const_name("numpy.typing.ArrayLike"))
    bool from_python(handle src, uint8_t, cleanup_list*) noexcept
    {
        // (always accepted: a failed conversion is raised with the argument's name by checked())
        try
        {
            std::string why;
            if (!subpix_py::toArray(src, value, why)) value.error = why.empty() ? "not an array" : why;
        }
        catch (const std::exception& e) { value = subpix_py::Array(); value.error = e.what(); }
        PyErr_Clear();
        return true;
    }
    static handle from_cpp(const subpix_py::Array& a, rv_policy, cleanup_list*) noexcept
    {
        return subpix_py::result(a).release();
    }
};

template <> struct type_caster<subpix_py::Out>
{
    NB_TYPE_CASTER(subpix_py::Out, const_name("numpy.typing.NDArray[typing.Any]"))
    bool from_python(handle, uint8_t, cleanup_list*) noexcept { return false; }
    static handle from_cpp(const subpix_py::Out& o, rv_policy, cleanup_list*) noexcept
    {
        return o.obj.is_valid() ? o.obj.inc_ref() : none().release();
    }
};

//! a sequence of N numbers (a tuple, a list, a 1-D array); integers when T is
template <typename T, size_t N>
static bool numbers(handle src, T (&v)[N])
{
    if (!PySequence_Check(src.ptr()) || PyUnicode_Check(src.ptr())) return false;
    Py_ssize_t n = PySequence_Size(src.ptr());
    if (n != (Py_ssize_t)N) { PyErr_Clear(); return false; }
    for (size_t i = 0; i < N; i++)
    {
        PyObject* item = PySequence_GetItem(src.ptr(), (Py_ssize_t)i);
        if (!item) { PyErr_Clear(); return false; }
        bool ok;
        if (std::is_integral<T>::value)
        {
            PyObject* idx = PyNumber_Index(item);  // ints and numpy integers, not floats (as cv2)
            ok = idx != nullptr;
            if (ok) { long long x = PyLong_AsLongLong(idx); ok = !PyErr_Occurred(); v[i] = (T)x; Py_DECREF(idx); }
        }
        else
        {
            double x = PyFloat_AsDouble(item);
            ok = !(x == -1.0 && PyErr_Occurred());
            v[i] = (T)x;
        }
        Py_DECREF(item);
        if (!ok) { PyErr_Clear(); return false; }
    }
    return true;
}

//! OpenCV's small value types as cv2 takes them: a sequence of numbers (Size and Rect of ints, as
//! cv2, which refuses floats there; TermCriteria as (type, maxCount, epsilon))
template <typename T> struct Fields;
template <> struct Fields<cv::Size>
{
    using E = int; static constexpr size_t N = 2;
    static constexpr auto name = const_name("tuple[int, int]");
    static bool make(const E* v, cv::Size& x) { x = cv::Size(v[0], v[1]); return true; }
    static object tuple(const cv::Size& x) { return make_tuple(x.width, x.height); }
};
template <> struct Fields<cv::Rect>
{
    using E = int; static constexpr size_t N = 4;
    static constexpr auto name = const_name("tuple[int, int, int, int]");
    static bool make(const E* v, cv::Rect& x) { x = cv::Rect(v[0], v[1], v[2], v[3]); return true; }
    static object tuple(const cv::Rect& x) { return make_tuple(x.x, x.y, x.width, x.height); }
};
template <> struct Fields<cv::Point2d>
{
    using E = double; static constexpr size_t N = 2;
    static constexpr auto name = const_name("tuple[float, float]");
    static bool make(const E* v, cv::Point2d& x) { x = cv::Point2d(v[0], v[1]); return true; }
    static object tuple(const cv::Point2d& x) { return make_tuple(x.x, x.y); }
};
template <> struct Fields<cv::TermCriteria>
{
    using E = double; static constexpr size_t N = 3;
    static constexpr auto name = const_name("tuple[int, int, float]");
    static bool make(const E* v, cv::TermCriteria& x)
    {
        if (v[0] != (int)v[0] || v[1] != (int)v[1]) return false;
        x = cv::TermCriteria((int)v[0], (int)v[1], v[2]);
        return true;
    }
    static object tuple(const cv::TermCriteria& x) { return make_tuple(x.type, x.maxCount, x.epsilon); }
};

template <typename T> struct small_caster
{
    using F = Fields<T>;
    NB_TYPE_CASTER(T, F::name)
    bool from_python(handle src, uint8_t, cleanup_list*) noexcept
    {
        typename F::E v[F::N];
        return numbers(src, v) && F::make(v, value);
    }
    static handle from_cpp(const T& x, rv_policy, cleanup_list*) noexcept { return F::tuple(x).release(); }
};
template <> struct type_caster<cv::Size> : small_caster<cv::Size> {};
template <> struct type_caster<cv::Rect> : small_caster<cv::Rect> {};
template <> struct type_caster<cv::Point2d> : small_caster<cv::Point2d> {};
template <> struct type_caster<cv::TermCriteria> : small_caster<cv::TermCriteria> {};

}}  // namespace nanobind::detail

namespace subpix_py {

//! raises TypeError("<name>: <why>") for the first argument that was no array
static void checked(std::initializer_list<std::pair<const Array*, const char*>> args)
{
    for (const auto& a : args)
        if (!a.first->error.empty())
            throw nb::type_error((std::string(a.second) + ": " + a.first->error).c_str());
}

//! the C++ call, without the GIL (other Python threads run while corners are refined)
template <typename F>
static void released(F&& f)
{
    nb::gil_scoped_release unlock;
    f();
}

static void translate(const std::exception_ptr& p, void* payload)
{
    try { std::rethrow_exception(p); }
    catch (const cv::Exception& e)
    {
        // subpix.error with cv2.error's attributes: code, err, func, file, line, msg
        nb::handle type((PyObject*)payload);
        nb::object exc = type(nb::str(e.what()));
        exc.attr("code") = (int)e.code;  // (an enum in 5.x, an int in 4.x)
        exc.attr("err") = e.err;
        exc.attr("func") = e.func;
        exc.attr("file") = e.file;
        exc.attr("line") = e.line;
        exc.attr("msg") = e.msg;
        PyErr_SetObject(type.ptr(), exc.ptr());
    }
}

static const cv::CornerModelParams& defaultParams()
{
    static const cv::CornerModelParams p;
    return p;
}

}  // namespace subpix_py

using subpix_py::Array;
using subpix_py::Out;
using subpix_py::released;
using subpix_py::result;
using subpix_py::outputMat;

//! an array argument: None is accepted (an empty matrix, as cv2's noArray())
static auto A(const char* name) { return nb::arg(name).none(); }

NB_MODULE(_subpix, m)
{
    m.doc() = "Sub-pixel corners at the Cramér–Rao bound (OpenCV's subpix module) with cv2's API.";

    // (the module holds the exception type; the translator borrows it)
    PyObject* error = PyErr_NewExceptionWithDoc(
        "subpix.error", "A failed check of the module (OpenCV's cv::Exception), with the attributes of cv2.error: "
        "code, err, func, file, line, msg.", PyExc_Exception, nullptr);
    m.attr("error") = nb::steal(error);
    nb::register_exception_translator(subpix_py::translate, error);

    m.attr("__version__") = SUBPIX_VERSION;
    m.attr("opencv_version") = CV_VERSION;  // the private OpenCV inside the package

    // ---- constants (cv2 exposes the module's enums as integers of these names)
#define SUBPIX_CONST(name) m.attr(#name) = (int)cv::name
    SUBPIX_CONST(CORNER_MODEL_TANH); SUBPIX_CONST(CORNER_MODEL_EXACT);
    SUBPIX_CONST(CORNER_CONVERGED); SUBPIX_CONST(CORNER_MAX_ITER); SUBPIX_CONST(CORNER_CLIPPED);
    SUBPIX_CONST(CORNER_GRADIENT); SUBPIX_CONST(CORNER_FAILED); SUBPIX_CONST(CORNER_DIVERGED);
    SUBPIX_CONST(CORNER_LOW_CONTRAST); SUBPIX_CONST(CORNER_DEGENERATE); SUBPIX_CONST(CORNER_OUTSIDE);
    SUBPIX_CONST(CORNER_MODEL_MISMATCH);
    SUBPIX_CONST(CORNER_TYPE_AUTO); SUBPIX_CONST(CORNER_TYPE_X); SUBPIX_CONST(CORNER_TYPE_L);
    SUBPIX_CONST(CORNER_TYPE_GRADIENT);
    SUBPIX_CONST(CORNER_COL_STATUS); SUBPIX_CONST(CORNER_COL_RMSE); SUBPIX_CONST(CORNER_COL_SIGMA);
    SUBPIX_CONST(CORNER_COL_ALPHA); SUBPIX_CONST(CORNER_COL_BETA); SUBPIX_CONST(CORNER_COL_GAIN);
    SUBPIX_CONST(CORNER_COL_OFFSET); SUBPIX_CONST(CORNER_COL_ITERATIONS); SUBPIX_CONST(CORNER_COL_COV_XX);
    SUBPIX_CONST(CORNER_COL_COV_XY); SUBPIX_CONST(CORNER_COL_COV_YY); SUBPIX_CONST(CORNER_COL_SHIFT);
    SUBPIX_CONST(CORNER_COL_CURV_A); SUBPIX_CONST(CORNER_COL_CURV_B); SUBPIX_CONST(CORNER_COL_TYPE);
    SUBPIX_CONST(CORNER_COL_NOISE); SUBPIX_CONST(CORNER_COL_OFFSET_U); SUBPIX_CONST(CORNER_COL_OFFSET_V);
    SUBPIX_CONST(CORNER_COL_GAIN_U); SUBPIX_CONST(CORNER_COL_GAIN_V); SUBPIX_CONST(CORNER_RESULT_COLS);
    SUBPIX_CONST(CORNER_LIGHT_UNIFORM); SUBPIX_CONST(CORNER_LIGHT_AUTO); SUBPIX_CONST(CORNER_LIGHT_PLANES);
    SUBPIX_CONST(CORNER_WEIGHTS_BOXPLOT); SUBPIX_CONST(CORNER_WEIGHTS_INFORMATION);
#undef SUBPIX_CONST
    // cv2's criteria flags, so that a script needs no cv2 for them
    m.attr("TERM_CRITERIA_COUNT") = (int)cv::TermCriteria::COUNT;
    m.attr("TERM_CRITERIA_MAX_ITER") = (int)cv::TermCriteria::MAX_ITER;
    m.attr("TERM_CRITERIA_EPS") = (int)cv::TermCriteria::EPS;

    // ---- CornerModelParams, the fields of cv2.CornerModelParams
    using P = cv::CornerModelParams;
    nb::class_<P>(m, "CornerModelParams", "Options of cornerSubPixModelEx(); the defaults are cornerSubPixModel()'s.")
        .def(nb::init<>())
        .def_rw("model", &P::model, "CORNER_MODEL_EXACT (default) or CORNER_MODEL_TANH (the paper's approximation)")
        .def_rw("initialSigma", &P::initialSigma, "starting blur (px); <= 0: estimated from the window")
        .def_rw("tanhRho", &P::tanhRho, "rho of the tanh model, erf(x) ~ tanh(rho x)")
        .def_rw("pixelQuadrature", &P::pixelQuadrature, "1: model at pixel centres; 2..4: n x n Gauss-Legendre points per pixel")
        .def_rw("lmDamping", &P::lmDamping, "initial Levenberg-Marquardt damping, relative to diag(J^T J)")
        .def_rw("lmMaxRejects", &P::lmMaxRejects, "rejected steps in a row before the fit stops")
        .def_rw("maxShift", &P::maxShift, "largest distance from the input corner (px); <= 0: half the smaller side of winSize, at least 2")
        .def_rw("minContrast", &P::minContrast, "smallest gain accepted (gray levels); <= 0: 1% of the integer depth's range")
        .def_rw("minSNR", &P::minSNR, "smallest gain / residual noise accepted")
        .def_rw("curvedEdges", &P::curvedEdges, "also fit each edge as a parabola (strong lens distortion)")
        .def_rw("useThreads", &P::useThreads, "refine the corners in parallel; the results do not depend on it")
        .def_rw("cornerType", &P::cornerType, "CORNER_TYPE_AUTO, CORNER_TYPE_X or CORNER_TYPE_L")
        .def_rw("gradientFallback", &P::gradientFallback, "refine what no model explains by cv::cornerSubPix's method (CORNER_GRADIENT)")
        .def_prop_rw("cameraMatrix",
            [](const P& p) { return Out{subpix_py::fromMat(p.cameraMatrix.clone())}; },
            [](P& p, Array a) { subpix_py::checked({{&a, "cameraMatrix"}}); p.cameraMatrix = a.mat.clone(); },
            nb::for_setter(nb::arg("value").none()),
            "3x3 camera matrix of the image (the calibrated lens); None: edges straight in the image")
        .def_prop_rw("distCoeffs",
            [](const P& p) { return Out{subpix_py::fromMat(p.distCoeffs.clone())}; },
            [](P& p, Array a) { subpix_py::checked({{&a, "distCoeffs"}}); p.distCoeffs = a.mat.clone(); },
            nb::for_setter(nb::arg("value").none()),
            "distortion of cv2.projectPoints (or cv2.fisheye's k1..k4 when fisheye)")
        .def_rw("fisheye", &P::fisheye, "distCoeffs are cv2.fisheye's")
        .def_rw("illumination", &P::illumination, "CORNER_LIGHT_UNIFORM, CORNER_LIGHT_AUTO (default) or CORNER_LIGHT_PLANES")
        .def_rw("censorClipped", &P::censorClipped, "pixels at the clipping levels are censored observations (Tobit)")
        .def_rw("clipLow", &P::clipLow, "censoring level; clipLow = clipHigh = 0: the depth's limits")
        .def_rw("clipHigh", &P::clipHigh, "see clipLow")
        .def_rw("neighbourCells", &P::neighbourCells, "the call's other corners bound each corner's window")
        .def_rw("correlatedNoise", &P::correlatedNoise, "the noise may be correlated between neighbouring pixels (JPEG, demosaicing, sharpening): the covariance columns add the sandwich of its autocovariance within 4 px (times 1 + the estimate's sampling variance), and CORNER_LIGHT_AUTO's plane test counts in units of its low-frequency density");

    // ---- functions (signatures of the cv2 bindings: required inputs first, then the optional
    // outputs and defaulted arguments in their C++ order)
    m.def("cornerSubPixModel",
        [](Array image, Array corners, cv::Size winSize, cv::Size zeroZone, cv::TermCriteria criteria) {
            subpix_py::checked({{&image, "image"}, {&corners, "corners"}});
            cv::Mat& c = outputMat(corners);
            released([&] { cv::cornerSubPixModel(image.mat, c, winSize, zeroZone, criteria); });
            return Out{result(corners)};
        },
        A("image"), A("corners"), "winSize"_a, "zeroZone"_a, "criteria"_a,
        "cornerSubPixModel(image, corners, winSize, zeroZone, criteria) -> corners\n\n"
        "Refines corner locations by fitting a blurred-corner model: a drop-in for cv2.cornerSubPix\n"
        "(same arguments, same meaning). An array of the corners (float32 or float64, (N, 1, 2) or\n"
        "(N, 2)) is refined in place and returned, as by cv2; a list, a strided or read-only array is\n"
        "copied. image: 1, 3 or 4 channels (BGR/BGRA), uint8, uint16, float32 or\n"
        "float64. winSize: half the window's side (at least 2). A corner that cannot be refined keeps\n"
        "its input position; cornerSubPixModelEx() says why.");

    m.def("cornerSubPixModelEx",
        [](Array image, Array corners, cv::Size winSize, cv::Size zeroZone, cv::TermCriteria criteria,
           Array results, const cv::CornerModelParams& params) {
            subpix_py::checked({{&image, "image"}, {&corners, "corners"}, {&results, "results"}});
            cv::Mat& c = outputMat(corners);
            cv::Mat& r = outputMat(results);
            released([&] { cv::cornerSubPixModelEx(image.mat, c, winSize, zeroZone, criteria, r, params); });
            return std::make_tuple(Out{result(corners)}, Out{result(results)});
        },
        A("image"), A("corners"), "winSize"_a, "zeroZone"_a, "criteria"_a, A("results") = nb::none(),
        "params"_a = subpix_py::defaultParams(),
        "cornerSubPixModelEx(image, corners, winSize, zeroZone, criteria[, results[, params]]) -> corners, results\n\n"
        "As cornerSubPixModel(), with options (CornerModelParams) and a row of results per corner:\n"
        "an (N, CORNER_RESULT_COLS) float64 array, columns CORNER_COL_* (status, fit RMSE, blur,\n"
        "edge angles, gain, offset, iterations, 2x2 position covariance, shift, curvatures, type,\n"
        "noise, illumination slopes). Corners with status >= CORNER_FAILED keep their input.");

    m.def("cornerSubPixQuad",
        [](Array image, Array corners, int halfWidth, cv::TermCriteria criteria, Array results,
           const cv::CornerModelParams& params) {
            subpix_py::checked({{&image, "image"}, {&corners, "corners"}, {&results, "results"}});
            cv::Mat& c = outputMat(corners);
            cv::Mat& r = outputMat(results);
            released([&] { cv::cornerSubPixQuad(image.mat, c, halfWidth, criteria, r, params); });
            return std::make_tuple(Out{result(corners)}, Out{result(results)});
        },
        A("image"), A("corners"), "halfWidth"_a, "criteria"_a, A("results") = nb::none(),
        "params"_a = subpix_py::defaultParams(),
        "cornerSubPixQuad(image, corners, halfWidth, criteria[, results[, params]]) -> corners, results\n\n"
        "Refines the four corners of quadrilaterals with straight edges (ArUco / AprilTag outlines,\n"
        "squares) by fitting their four blurred edges whole. corners: 4*M points, four consecutive\n"
        "ones a convex quadrilateral (as cv2.aruco's markers). halfWidth: pixels within this distance\n"
        "of an edge are fitted (px, at least 2). results: a row per corner as cornerSubPixModelEx's.");

    m.def("cornerPositionCRLB",
        [](cv::Point2d corner, double alpha, double beta, double sigma, double gain, double offset,
           double noiseSigma, cv::Size winSize, const cv::CornerModelParams& params, Array covariance) {
            subpix_py::checked({{&covariance, "covariance"}});
            cv::Mat& cov = outputMat(covariance);
            double bound = 0;
            released([&] {
                bound = cv::cornerPositionCRLB(corner, alpha, beta, sigma, gain, offset, noiseSigma, winSize, params, cov);
            });
            return std::make_tuple(bound, Out{result(covariance)});
        },
        "corner"_a, "alpha"_a, "beta"_a, "sigma"_a, "gain"_a, "offset"_a, "noiseSigma"_a, "winSize"_a,
        "params"_a = subpix_py::defaultParams(), A("covariance") = nb::none(),
        "cornerPositionCRLB(corner, alpha, beta, sigma, gain, offset, noiseSigma, winSize[, params[, covariance]]) -> retval, covariance\n\n"
        "The Cramer-Rao lower bound of the corner position (px, RMS radial) for the model\n"
        "cornerSubPixModelEx() fits, with all its parameters unknown, over the window of winSize at\n"
        "white noise noiseSigma; covariance: the 2x2 position block of the inverse Fisher information.\n"
        "corner: relative to the centre of the window's central pixel.");

    m.def("cornerWeights",
        [](Array results, Array weights, int method, double whisker) {
            subpix_py::checked({{&results, "results"}, {&weights, "weights"}});
            cv::Mat& w = outputMat(weights);
            released([&] { cv::cornerWeights(results.mat, w, method, whisker); });
            return Out{result(weights)};
        },
        A("results"), A("weights") = nb::none(), "method"_a = (int)cv::CORNER_WEIGHTS_BOXPLOT, "whisker"_a = 1.5,
        "cornerWeights(results[, weights[, method[, whisker]]]) -> weights\n\n"
        "Per-corner weights from the fit results (paper Eq. 12: the boxplot self-check of the fit\n"
        "RMSE): the (N, CORNER_RESULT_COLS) results of cornerSubPixModelEx() or N RMSE values.\n"
        "method: CORNER_WEIGHTS_BOXPLOT (0/1) or CORNER_WEIGHTS_INFORMATION. Returns (N, 1) float64.");

    m.def("solvePnPWeighted",
        [](Array objectPoints, Array imagePoints, Array cameraMatrix, Array distCoeffs, Array weights,
           Array rvec, Array tvec, bool useExtrinsicGuess, cv::TermCriteria criteria) {
            subpix_py::checked({{&objectPoints, "objectPoints"}, {&imagePoints, "imagePoints"}, {&cameraMatrix, "cameraMatrix"}, {&distCoeffs, "distCoeffs"}, {&weights, "weights"}, {&rvec, "rvec"}, {&tvec, "tvec"}});
            cv::Mat& r = outputMat(rvec);
            cv::Mat& t = outputMat(tvec);
            bool ok = false;
            released([&] {
                ok = cv::solvePnPWeighted(objectPoints.mat, imagePoints.mat, cameraMatrix.mat, distCoeffs.mat,
                                          weights.mat, r, t, useExtrinsicGuess, criteria);
            });
            return std::make_tuple(ok, Out{result(rvec)}, Out{result(tvec)});
        },
        A("objectPoints"), A("imagePoints"), A("cameraMatrix"), A("distCoeffs"), A("weights"),
        A("rvec") = nb::none(), A("tvec") = nb::none(), "useExtrinsicGuess"_a = false,
        "criteria"_a = cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12),
        "solvePnPWeighted(objectPoints, imagePoints, cameraMatrix, distCoeffs, weights[, rvec[, tvec[, useExtrinsicGuess[, criteria]]]]) -> retval, rvec, tvec\n\n"
        "Pose from weighted 3D-2D correspondences minimising the object-space collinearity error\n"
        "(paper Eq. 13-15). weights: None (all 1), N scalars (cornerWeights()) or N 2x2 covariances\n"
        "(N x 4). retval False (rvec, tvec as given) when too few points have weight or none is found.");

    m.def("solvePnPWeightedEx",
        [](Array objectPoints, Array imagePoints, Array cameraMatrix, Array distCoeffs, Array weights,
           Array rvec, Array tvec, Array covariance, bool useExtrinsicGuess, cv::TermCriteria criteria) {
            subpix_py::checked({{&objectPoints, "objectPoints"}, {&imagePoints, "imagePoints"}, {&cameraMatrix, "cameraMatrix"}, {&distCoeffs, "distCoeffs"}, {&weights, "weights"}, {&rvec, "rvec"}, {&tvec, "tvec"}, {&covariance, "covariance"}});
            cv::Mat& r = outputMat(rvec);
            cv::Mat& t = outputMat(tvec);
            cv::Mat& c = outputMat(covariance);
            bool ok = false;
            double factor = 0;
            released([&] {
                ok = cv::solvePnPWeightedEx(objectPoints.mat, imagePoints.mat, cameraMatrix.mat, distCoeffs.mat,
                                            weights.mat, r, t, c, factor, useExtrinsicGuess, criteria);
            });
            return std::make_tuple(ok, Out{result(rvec)}, Out{result(tvec)}, Out{result(covariance)}, factor);
        },
        A("objectPoints"), A("imagePoints"), A("cameraMatrix"), A("distCoeffs"), A("weights"),
        A("rvec") = nb::none(), A("tvec") = nb::none(), A("covariance") = nb::none(), "useExtrinsicGuess"_a = false,
        "criteria"_a = cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12),
        "solvePnPWeightedEx(objectPoints, imagePoints, cameraMatrix, distCoeffs, weights[, rvec[, tvec[, covariance[, useExtrinsicGuess[, criteria]]]]]) -> retval, rvec, tvec, covariance, varianceFactor\n\n"
        "solvePnPWeighted() with the 6x6 covariance of (rvec, tvec): the inverse information of the\n"
        "weighted residual at the pose, scaled by varianceFactor = chi^2 / (2m - 6) for scalar weights\n"
        "and, with 2x2 covariances, where the residual's chi-square test (1 %) finds them too small.\n"
        "retval False (outputs as given) as solvePnPWeighted(), and with fewer than 4 weighted points.");

    m.def("renderChessboard",
        [](cv::Rect roi, Array cameraMatrix, Array distCoeffs, Array rvec, Array tvec, cv::Size boardSquares,
           double squareSize, double gMin, double gMax, double psfSigma, Array image, int supersample, bool fisheye) {
            subpix_py::checked({{&cameraMatrix, "cameraMatrix"}, {&distCoeffs, "distCoeffs"}, {&rvec, "rvec"}, {&tvec, "tvec"}, {&image, "image"}});
            cv::Mat& img = outputMat(image);
            released([&] {
                cv::renderChessboard(img, roi, cameraMatrix.mat, distCoeffs.mat, rvec.mat, tvec.mat, boardSquares,
                                     squareSize, gMin, gMax, psfSigma, supersample, fisheye);
            });
            return Out{result(image)};
        },
        "roi"_a, A("cameraMatrix"), A("distCoeffs"), A("rvec"), A("tvec"), "boardSquares"_a, "squareSize"_a,
        "gMin"_a, "gMax"_a, "psfSigma"_a, A("image") = nb::none(), "supersample"_a = 8, "fisheye"_a = false,
        "renderChessboard(roi, cameraMatrix, distCoeffs, rvec, tvec, boardSquares, squareSize, gMin, gMax, psfSigma[, image[, supersample[, fisheye]]]) -> image\n\n"
        "Renders a chessboard of boardSquares squares seen by a pinhole camera with lens distortion\n"
        "(pixel-integrated, supersampled, Gaussian PSF psfSigma): float32 pixels roi (x, y, w, h) of\n"
        "the image, no noise. The exact ground truth: projectChessboardCorners().");

    m.def("renderPlanarTarget",
        [](cv::Rect roi, Array cameraMatrix, Array distCoeffs, Array rvec, Array tvec, Array pattern,
           double cellSize, double gMin, double gMax, double psfSigma, Array image, int supersample, bool fisheye) {
            subpix_py::checked({{&cameraMatrix, "cameraMatrix"}, {&distCoeffs, "distCoeffs"}, {&rvec, "rvec"}, {&tvec, "tvec"}, {&pattern, "pattern"}, {&image, "image"}});
            cv::Mat& img = outputMat(image);
            released([&] {
                cv::renderPlanarTarget(img, roi, cameraMatrix.mat, distCoeffs.mat, rvec.mat, tvec.mat, pattern.mat,
                                       cellSize, gMin, gMax, psfSigma, supersample, fisheye);
            });
            return Out{result(image)};
        },
        "roi"_a, A("cameraMatrix"), A("distCoeffs"), A("rvec"), A("tvec"), A("pattern"), "cellSize"_a,
        "gMin"_a, "gMax"_a, "psfSigma"_a, A("image") = nb::none(), "supersample"_a = 8, "fisheye"_a = false,
        "renderPlanarTarget(roi, cameraMatrix, distCoeffs, rvec, tvec, pattern, cellSize, gMin, gMax, psfSigma[, image[, supersample[, fisheye]]]) -> image\n\n"
        "Renders a planar target of square cells (pattern: uint8, 0 dark, else bright; ArUco,\n"
        "ChArUco, chessboards) exactly as renderChessboard() does.");

    m.def("projectChessboardCorners",
        [](Array cameraMatrix, Array distCoeffs, Array rvec, Array tvec, cv::Size boardSquares, double squareSize,
           Array corners, bool fisheye) {
            subpix_py::checked({{&cameraMatrix, "cameraMatrix"}, {&distCoeffs, "distCoeffs"}, {&rvec, "rvec"}, {&tvec, "tvec"}, {&corners, "corners"}});
            cv::Mat& c = outputMat(corners);
            released([&] {
                cv::projectChessboardCorners(c, cameraMatrix.mat, distCoeffs.mat, rvec.mat, tvec.mat, boardSquares,
                                             squareSize, fisheye);
            });
            return Out{result(corners)};
        },
        A("cameraMatrix"), A("distCoeffs"), A("rvec"), A("tvec"), "boardSquares"_a, "squareSize"_a,
        A("corners") = nb::none(), "fisheye"_a = false,
        "projectChessboardCorners(cameraMatrix, distCoeffs, rvec, tvec, boardSquares, squareSize[, corners[, fisheye]]) -> corners\n\n"
        "The inner corners of the board renderChessboard() draws, projected with the same camera:\n"
        "float64 (N, 1, 2), row by row, in cv2.findChessboardCorners' order.");

    // ---- for python/tests/bench_overhead.py: the C++ call alone, timed in C++ (s per call)
    m.def("_time_cornerSubPixModel",
        [](Array image, Array corners, cv::Size winSize, cv::Size zeroZone, cv::TermCriteria criteria, int repeats) {
            subpix_py::checked({{&image, "image"}, {&corners, "corners"}});
            cv::Mat init = corners.mat.clone(), work;
            int64 ticks = 0;
            released([&] {
                for (int r = 0; r < repeats; r++)
                {
                    init.copyTo(work);  // (a fresh start each time, outside the timed call, as the Python side)
                    int64 t0 = cv::getTickCount();
                    cv::cornerSubPixModel(image.mat, work, winSize, zeroZone, criteria);
                    ticks += cv::getTickCount() - t0;
                }
            });
            return (double)ticks / cv::getTickFrequency() / std::max(repeats, 1);
        },
        A("image"), A("corners"), "winSize"_a, "zeroZone"_a, "criteria"_a, "repeats"_a);

    // ---- the private OpenCV's threads (cv2.setNumThreads does not reach it)
    m.def("setNumThreads", [](int nthreads) { cv::setNumThreads(nthreads); }, "nthreads"_a,
        "setNumThreads(nthreads) -> None\n\nThreads of this package's parallel loops (its own OpenCV's\n"
        "cv::setNumThreads; cv2.setNumThreads does not reach it). 0: sequential; < 0: the default.");
    m.def("getNumThreads", []() { return cv::getNumThreads(); },
        "getNumThreads() -> int\n\nThreads of this package's parallel loops (see setNumThreads).");
}
