# SPDX-License-Identifier: GPL-3.0-or-later
"""The C library through ctypes: where it is found, the prototypes used, and the
few public structs the package fills or reads (mirrors of include/corosub/*.h;
tests/python/layout.c prints the C layouts and the tests compare them)."""
import ctypes
import ctypes.util
import os
import subprocess

c_real = ctypes.c_double
c_index = ctypes.c_int64
c_real_p = ctypes.POINTER(c_real)
c_index_p = ctypes.POINTER(c_index)
NAME_MAX = 64  # CSUB_MODEL_NAME_MAX

_HERE = os.path.dirname(os.path.abspath(__file__))


def _candidates():
    env = os.environ.get("CSUB_LIBRARY")
    if env:
        yield env
        return
    # a source checkout: python/corosub/ next to build/ (scripts/common.sh builds there)
    build = os.environ.get("CSUB_BUILD") or os.path.join(_HERE, "..", "..", "build")
    yield os.path.join(build, "libcorosub.so")
    # an installed library: its pkg-config file (cmake --install --prefix P, with
    # PKG_CONFIG_PATH=P/lib/pkgconfig), else the loader's path
    try:
        libdir = subprocess.run(["pkg-config", "--variable=libdir", "corosub"],
                                capture_output=True, text=True, timeout=10).stdout.strip()
        if libdir:
            yield os.path.join(libdir, "libcorosub.so")
    except (OSError, subprocess.SubprocessError):
        pass
    found = ctypes.util.find_library("corosub")
    if found:
        yield found


def _load():
    tried = []
    for path in _candidates():
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            tried.append(f"{path}: {e}")
    raise ImportError("corosub: libcorosub not found (set CSUB_LIBRARY to the .so, build "
                      "it with scripts/test into build/, or install it); tried: "
                      + "; ".join(tried or ["nothing"]))


lib, library_path = _load()



class Owner:
    """An object owning C memory: close() frees it; also on collection and at the end of
    a `with` block."""

    def close(self):
        raise NotImplementedError

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# ------------------------------------------------------------------ structs


class SparseCSC(ctypes.Structure):  # csub_sparse (sparse.h)
    _fields_ = [("nrows", c_index), ("ncols", c_index), ("nnz", c_index),
                ("colptr", c_index_p), ("rowind", c_index_p), ("values", c_real_p)]


class Location(ctypes.Structure):  # csub_model_location (model.h)
    _fields_ = [("file", ctypes.c_char_p), ("line", ctypes.c_int), ("col", ctypes.c_int)]


class Param(ctypes.Structure):  # csub_model_param (model.h)
    _fields_ = [("name", ctypes.c_char * NAME_MAX), ("is_string", ctypes.c_int),
                ("number", c_real), ("string", ctypes.c_char_p), ("loc", Location)]


class StudyFe(ctypes.Structure):  # csub_study_fe (study.h)
    _fields_ = [("model", ctypes.c_void_p), ("substructure", ctypes.c_int),
                ("mesh", ctypes.c_void_p), ("fe", ctypes.c_void_p),
                ("node_point", c_index_p)]


class PathSample(ctypes.Structure):  # csub_study_path_sample (study.h)
    _fields_ = [("step", ctypes.c_long), ("type", ctypes.c_char_p), ("lambda_", c_real),
                ("load", c_real), ("arc", c_real), ("newton_iters", ctypes.c_int),
                ("det_sign", ctypes.c_int), ("unstable_parity", ctypes.c_int),
                ("n_unstable", c_index), ("tip", c_real * 6), ("deflection", c_real),
                ("ovalization", c_real), ("ovalization_x", c_real), ("z", c_real_p)]


PATH_POINT_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(PathSample))


class PathOptions(ctypes.Structure):  # csub_study_path_options (study.h)
    _fields_ = [("resume", ctypes.c_int), ("vtu_every", ctypes.c_int),
                ("load_drop", c_real), ("eigenvalue", ctypes.c_int),
                ("max_points", ctypes.c_long), ("point_cb", PATH_POINT_FN),
                ("point_user", ctypes.c_void_p)]


class StiffnessSample(ctypes.Structure):  # csub_study_stiffness_sample (study.h)
    _fields_ = [("kind", ctypes.c_int), ("index", ctypes.c_long), ("parameter", c_real),
                ("rate", c_real), ("n", ctypes.c_int), ("freq_hz", c_real_p),
                ("label", ctypes.POINTER(ctypes.c_char_p)), ("point_type", ctypes.c_char_p),
                ("deflection", c_real)]


STIFFNESS_POINT_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p,
                                      ctypes.POINTER(StiffnessSample))


class StiffnessOptions(ctypes.Structure):  # csub_study_stiffness_options (study.h)
    _fields_ = [("kind", ctypes.c_int), ("method", ctypes.c_int), ("n_modes", ctypes.c_int),
                ("n_points", ctypes.c_int), ("rate_max", c_real), ("path_every", ctypes.c_int),
                ("point_cb", STIFFNESS_POINT_FN), ("point_user", ctypes.c_void_p)]


class RunOptions(ctypes.Structure):  # csub_run_options (dyn.h; sig_atomic_t is int)
    _fields_ = [("resume", ctypes.c_int), ("stop_time", c_real), ("checkpoint_wall", c_real),
                ("checkpoint_rows", ctypes.c_long),
                ("interrupt", ctypes.POINTER(ctypes.c_int)), ("dcj_lsetup", c_real),
                ("threads", ctypes.c_int), ("stop_on_instability", ctypes.c_int),
                ("instability_dwell", c_real), ("stability", ctypes.c_int),
                ("keep_error_test", ctypes.c_int), ("post_critical_damping", c_real),
                ("stability_bound", c_real), ("post_critical_error", ctypes.c_int)]


class SweepOptions(ctypes.Structure):  # csub_sweep_options (study.h)
    _fields_ = [("param", ctypes.c_char * NAME_MAX), ("lo", c_real), ("hi", c_real),
                ("tol", c_real), ("criterion", ctypes.c_int), ("bound", c_real),
                ("workers", ctypes.c_int), ("per_round", ctypes.c_int),
                ("max_expand", ctypes.c_int), ("max_rounds", ctypes.c_int),
                ("resume", ctypes.c_int), ("inputs", ctypes.c_char * 128)]


MIRRORS = {"csub_sparse": SparseCSC, "csub_model_location": Location,
           "csub_model_param": Param, "csub_study_fe": StudyFe,
           "csub_study_path_sample": PathSample, "csub_study_path_options": PathOptions,
           "csub_study_stiffness_sample": StiffnessSample,
           "csub_study_stiffness_options": StiffnessOptions,
           "csub_run_options": RunOptions, "csub_sweep_options": SweepOptions}

ERROR_HANDLER = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.c_char_p, ctypes.c_int,
                                 ctypes.c_char_p, ctypes.c_char_p, ctypes.c_void_p)
LOG_HANDLER = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.c_char_p, ctypes.c_void_p)

# --------------------------------------------------------------- prototypes
_vp, _int, _cp = ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p
_vpp = ctypes.POINTER(ctypes.c_void_p)
_PROTOTYPES = {
    # core.h
    "csub_strerror": (_cp, [_int]),
    "csub_context_create": (_int, [_vpp]),
    "csub_context_free": (None, [_vpp]),
    "csub_context_last_error": (_cp, [_vp]),
    "csub_context_last_status": (_int, [_vp]),
    "csub_context_clear_error": (None, [_vp]),
    "csub_context_set_verbosity": (None, [_vp, _int]),
    "csub_context_set_log_handler": (None, [_vp, LOG_HANDLER, _vp]),
    # model.h
    "csub_model_load": (_int, [_vp, _cp, _int, ctypes.POINTER(_cp), _vpp]),
    "csub_model_free": (None, [_vpp]),
    "csub_model_parameter": (_int, [_vp, _cp, ctypes.POINTER(ctypes.POINTER(Param))]),
    # study.h
    "csub_study_validate_model": (_int, [_vp, _vp, _int]),
    "csub_study_check": (_int, [_vp, _vp, _vp]),
    "csub_study_modes": (_int, [_vp, _vp, _cp]),
    "csub_study_buckle": (_int, [_vp, _vp, _cp]),
    "csub_study_path": (_int, [_vp, _vp, _cp, ctypes.POINTER(PathOptions), _vp]),
    "csub_study_stiffness_options_from_model": (_int, [_vp, _vp,
                                                       ctypes.POINTER(StiffnessOptions)]),
    "csub_study_stiffness": (_int, [_vp, _vp, _cp, ctypes.POINTER(StiffnessOptions)]),
    "csub_sweep_criterion_parse": (_int, [_cp, ctypes.POINTER(_int)]),
    "csub_study_sweep": (_int, [_vp, _cp, _int, ctypes.POINTER(_cp),
                                ctypes.POINTER(SweepOptions), _cp, _vp]),
    "csub_study_accuracy": (_int, [_vp, _vp, _vp, _cp, _vp]),
    "csub_study_fe_build": (_int, [_vp, _vp, _int, _cp, _int,
                                   ctypes.POINTER(ctypes.POINTER(StudyFe))]),
    "csub_study_fe_free": (None, [ctypes.POINTER(ctypes.POINTER(StudyFe))]),
    # dyn.h
    "csub_run_options_default": (None, [ctypes.POINTER(RunOptions)]),
    "csub_study_run_ex": (_int, [_vp, _vp, _cp, ctypes.POINTER(RunOptions)]),
    # reduce.h
    "csub_study_reduce_run": (_int, [_vp, _vp, _cp]),
    "csub_study_reduce_as": (_int, [_vp, _vp, _int, _int, _cp, _int, _vpp, _vp,
                                    ctypes.POINTER(_int)]),
    "csub_reduced_free": (None, [_vpp]),
    "csub_reduced_size": (_int, [_vp]),
    "csub_reduced_n_frame": (_int, [_vp]),
    "csub_reduced_n_full": (c_index, [_vp]),
    "csub_reduced_stress_kind": (_int, [_vp]),
    "csub_reduced_basis": (c_real_p, [_vp]),
    "csub_reduced_linear": (c_real_p, [_vp]),
    "csub_reduced_tensor": (c_real_p, [_vp]),
    "csub_reduced_quartic": (c_real_p, [_vp]),
    "csub_reduced_mass": (c_real_p, [_vp]),
    "csub_reduced_load_vector": (c_real_p, [_vp]),
    "csub_reduced_modes": (_int, [_vp, _vp, _int, c_real_p, c_real_p]),
    # fe.h, mesh.h, sparse.h
    "csub_fe_n_unknowns": (c_index, [_vp]),
    "csub_fe_n_points": (c_index, [_vp]),
    "csub_fe_matrix_create": (_int, [_vp, ctypes.POINTER(ctypes.POINTER(SparseCSC))]),
    "csub_fe_linear_matrix": (_int, [_vp, ctypes.POINTER(SparseCSC)]),
    "csub_fe_tangent": (_int, [_vp, c_real_p, ctypes.POINTER(SparseCSC)]),
    "csub_fe_mass": (_int, [_vp, ctypes.POINTER(SparseCSC)]),
    "csub_fe_load_vector": (_int, [_vp, c_real_p]),
    "csub_fe_internal_force": (_int, [_vp, c_real_p, c_real_p]),
    "csub_fe_modes": (_int, [_vp, _int, c_real, c_real_p, c_real_p]),
    "csub_fe_expand": (_int, [_vp, c_real_p, c_real_p]),
    "csub_fe_dof_index": (c_index, [_vp, c_index, _int]),
    "csub_sparse_free": (None, [ctypes.POINTER(ctypes.POINTER(SparseCSC))]),
    "csub_mesh_n_nodes": (c_index, [_vp]),
    "csub_mesh_n_elements": (c_index, [_vp]),
    "csub_mesh_nodes_per_element": (_int, [_vp]),
    "csub_mesh_coordinates": (c_real_p, [_vp]),
    "csub_mesh_connectivity": (c_index_p, [_vp]),
}
for _name, (_res, _args) in _PROTOTYPES.items():
    _f = getattr(lib, _name)
    _f.restype, _f.argtypes = _res, _args

# libc's fopen/fclose for csub_study_check's FILE *
libc = ctypes.CDLL(None)
libc.fopen.restype, libc.fopen.argtypes = ctypes.c_void_p, [_cp, _cp]
libc.fclose.restype, libc.fclose.argtypes = _int, [ctypes.c_void_p]


def blas_threads(n):
    """Set OpenBLAS' thread count (as the CLI's run does); returns the previous count,
    or None if the library's BLAS is not OpenBLAS."""
    try:
        get, put = lib.openblas_get_num_threads, lib.openblas_set_num_threads
    except AttributeError:
        return None
    get.restype, put.argtypes = ctypes.c_int, [ctypes.c_int]
    old = get()
    put(n)
    return old
