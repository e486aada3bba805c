"""ShapeTF from Python: the library's Coin nodes through Pivy's field API.

``import shapetf`` loads libShapeTF (globally, so that its node classes live in the same Coin as
Pivy's), registers every node with ``shapetf_init()`` and returns Pivy objects, so everything
else is plain Pivy: ``node.getField("sliders")``, ``field.connectFrom(other)``, ``SoDB.readAll``.

The library is searched, in this order: the ``library`` argument of :func:`load`, the
``SHAPETF_LIBRARY`` environment variable, the installed library next to an installed module
(``_install.py``, written by ``cmake --install``, names its folder relative to the module), the
build tree next to this package (``build/libShapeTF.so``), then the system's loader path
(``libShapeTF.so.0``).
"""

import ctypes
import os

from pivy import coin

from . import _classes
from ._version import __version__

__all__ = ["load", "create", "field", "find", "read_iv", "render_png", "enable_headless_rendering", "classes",
           "__version__"]

_library = None
_class_cache = {}
_offscreen = None


def __getattr__(name):
    """``shapetf.SoTrapezoid`` and every other ShapeTF class (module attributes made on first use)."""
    if name.startswith("So"):
        load()
        if name not in _class_cache:
            so_type = coin.SoType.fromName(coin.SbName(name))
            if so_type.isBad() or hasattr(coin, name) or name in _classes.COIN_UNWRAPPED:
                raise AttributeError("shapetf has no class %s (Coin's own classes are in pivy.coin)" % name)
            _class_cache[name] = _classes.make_class(name, so_type)
        return _class_cache[name]
    raise AttributeError("module 'shapetf' has no attribute " + repr(name))


def classes():
    """The names of ShapeTF's Coin classes (nodes, engines, draggers, kits), each ``shapetf.<name>``."""
    load()
    return _classes.library_type_names()


def __dir__():
    return sorted(set(globals()) | set(classes()))


def _candidates(library):
    if library:
        yield library
    env = os.environ.get("SHAPETF_LIBRARY")
    if env:
        yield env
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        from . import _install
    except ImportError:
        _install = None
    if _install is not None:
        yield os.path.normpath(os.path.join(here, _install.LIBRARY_DIR, _install.LIBRARY_NAME))
    yield os.path.normpath(os.path.join(here, "..", "..", "build", "libShapeTF.so"))
    yield "libShapeTF.so.0"


def load(library=None):
    """Loads libShapeTF once and registers its nodes; returns the ctypes library."""
    global _library
    if _library is not None:
        return _library
    errors = []
    for path in _candidates(library):
        if os.path.sep in path and not os.path.exists(path):
            errors.append(path + ": no such file")
            continue
        try:
            lib = ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)
        except OSError as e:
            errors.append(str(e))
            continue
        lib.shapetf_init.restype = None
        lib.shapetf_init()
        lib.shapetf_enable_headless_rendering.restype = ctypes.c_int
        lib.shapetf_enable_headless_rendering.argtypes = [ctypes.c_char_p, ctypes.c_int]
        lib.shapetf_read_iv_file_into.restype = ctypes.c_int
        lib.shapetf_read_iv_file_into.argtypes = [ctypes.c_char_p, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
        _library = lib
        return lib
    raise ImportError("cannot load libShapeTF: " + "; ".join(errors))


def create(type_name):
    """A new node or engine of a registered type (e.g. "SoTFParams1D"), as a Pivy object."""
    load()
    t = coin.SoType.fromName(coin.SbName(type_name))
    if t == coin.SoType.badType():
        raise ValueError("no Coin type named " + repr(type_name) + " (is it a ShapeTF or Coin class?)")
    if not t.canCreateInstance():
        raise ValueError(type_name + " is abstract")
    return _classes.as_pivy(t.createInstance(), t)


def field(container, name):
    """The field `name` of a node or engine, cast to its concrete Pivy type (SoMFFloat, ...)."""
    f = container.getField(coin.SbName(name))
    if f is None:
        raise KeyError(container.getTypeId().getName().getString() + " has no field " + repr(name))
    return f


def find(root, type_name):
    """The first node of `type_name` (or derived) under `root`, searching the graph; None if none."""
    load()
    action = coin.SoSearchAction()
    action.setType(coin.SoType.fromName(coin.SbName(type_name)))
    action.setInterest(coin.SoSearchAction.FIRST)
    action.setSearchingAll(True)
    action.apply(root)
    path = action.getPath()
    return None if path is None else path.getTail()


def read_iv(path):
    """Reads an .iv file (a network, a TF) and returns its root SoSeparator (reference count 0, as
    ``SoDB.readAll``: ``ref()`` it); raises IOError with the library's message.

    The file is read by ``ShapeTF::readIvFile``, so the message is Coin's with the file and line
    ("FILE line N: Unknown field ..."), and only Inventor ASCII is read: a 3D Studio file or another
    format Coin would hang on is refused with what it looks like."""
    lib = load()
    message = ctypes.create_string_buffer(4096)
    holder = coin.SoSFNode()
    if not lib.shapetf_read_iv_file_into(os.fsencode(path), ctypes.c_void_p(int(holder.this)), message,
                                         len(message)):
        raise IOError(message.value.decode(errors="replace"))
    root = holder.getValue()
    root.ref()
    holder.setValue(None)
    root.unrefNoDelete()
    return coin.cast(root, "SoSeparator")


def enable_headless_rendering():
    """Makes SoOffscreenRenderer work without an X display (EGL); raises RuntimeError if it cannot."""
    lib = load()
    buf = ctypes.create_string_buffer(1024)
    if not lib.shapetf_enable_headless_rendering(buf, len(buf)):
        raise RuntimeError("headless rendering unavailable: " + buf.value.decode(errors="replace"))


def render_png(root, path, width=256, height=256, background=(0.0, 0.0, 0.0)):
    """Renders `root` offscreen to a PNG file of width x height; returns the RGB bytes (rows
    bottom to top). Raises RuntimeError when rendering or writing fails. Every call uses the same
    SoOffscreenRenderer, so one GL context serves a whole script (and its textures stay there)."""
    global _offscreen
    enable_headless_rendering()
    region = coin.SbViewportRegion(width, height)
    if _offscreen is None:
        _offscreen = coin.SoOffscreenRenderer(region)
        _offscreen.setComponents(coin.SoOffscreenRenderer.RGB)
    else:
        _offscreen.setViewportRegion(region)
    _offscreen.setBackgroundColor(coin.SbColor(*background))
    if not _offscreen.render(root):
        raise RuntimeError("SoOffscreenRenderer could not render")
    pixels = bytes(_offscreen.getBuffer())
    if not _offscreen.writeToFile(coin.SbString(path), coin.SbName("png")):
        raise RuntimeError(path + ": could not write the PNG (is libsimage available?)")
    return pixels
