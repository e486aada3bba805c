"""ShapeTF's Coin classes as Python classes, for Pivy users: ``shapetf.SoTrapezoid()`` makes a
node, ``shapetf.SoTFParams1D.HOUNSFIELD`` is an enum value, ``isinstance(node, shapetf.SoPCA)``
asks Coin's type system. The instances are Pivy proxies of the nearest class Pivy knows (SoNode,
SoEngine, SoBaseKit, SoDragger, ...), whose ``getTypeId()`` is the ShapeTF type."""

from pivy import coin


def pivy_class_name(so_type):
    """The name of the nearest class of `so_type` (itself or a parent) that Pivy wraps."""
    t = so_type
    while not t.isBad():
        # Coin names its own types without the prefix ("Node" for SoNode).
        for name in (t.getName().getString(), "So" + t.getName().getString()):
            if hasattr(coin, name):
                return name
        t = t.getParent()
    return "SoBase"


def as_pivy(instance, so_type):
    return coin.cast(instance, pivy_class_name(so_type))


def enum_values(so_type):
    """{field name: {ENUM_NAME: value}} for the SoSFEnum and SoMFEnum fields of a concrete type.
    Pivy does not return the names of SoSFEnum.getEnum(); a field's written value is its name."""
    if not so_type.canCreateInstance():
        return {}
    instance = as_pivy(so_type.createInstance(), so_type)
    instance.ref()
    result = {}
    try:
        fields = coin.SoFieldList()
        instance.getFields(fields)
        for i in range(fields.getLength()):
            f = fields[i]
            if f.isOfType(coin.SoSFEnum.getClassTypeId()):
                f = coin.cast(f, "SoSFEnum")
            elif f.isOfType(coin.SoMFEnum.getClassTypeId()):
                f = coin.cast(f, "SoMFEnum")
            else:
                continue
            name = instance.getFieldName(f)
            name = name if isinstance(name, str) else name.getString()
            values = {}
            for k in range(f.getNumEnums()):
                value = f.getEnum(k, coin.SbName())
                f.setValue(value)
                written = f.get()
                written = (written if isinstance(written, str) else written.getString()).strip().strip("[]").strip()
                values[written] = value
            result[name] = values
    finally:
        instance.unref()
    return result


class _CoinClass(type):
    """Metaclass: calling the class creates a Coin instance; isinstance asks Coin's isOfType."""

    def __call__(cls):
        return as_pivy(cls._so_type.createInstance(), cls._so_type) if cls._so_type.canCreateInstance() else \
            _abstract(cls.__name__)

    def __instancecheck__(cls, obj):
        return isinstance(obj, coin.SoBase) and obj.isOfType(cls._so_type)


def _abstract(name):
    raise TypeError(name + " is abstract")


def make_class(name, so_type):
    enums = enum_values(so_type)
    namespace = {
        "__doc__": "The Coin class %s (a %s for Pivy); enum fields: %s" % (
            name, pivy_class_name(so_type), ", ".join(sorted(enums)) or "none"),
        "_so_type": so_type,
        "enums": enums,
        "getClassTypeId": staticmethod(lambda: so_type),
    }
    # Each enum value as a class constant, as in C++ (SoTFParams1D::HOUNSFIELD); a name that two
    # fields give different values stays only in `enums`.
    seen = {}
    for values in enums.values():
        for enum_name, value in values.items():
            seen.setdefault(enum_name, set()).add(value)
    for enum_name, values in seen.items():
        if len(values) == 1 and enum_name.isidentifier():
            namespace[enum_name] = next(iter(values))
    return _CoinClass(name, (), namespace)


# Coin's own classes that Pivy 0.6.8 does not wrap either: not ShapeTF's.
COIN_UNWRAPPED = {"SoForeignFileKit", "SoSTLFileKit"}


def library_type_names():
    """The names of the registered Coin types that Pivy does not wrap: ShapeTF's classes."""
    types = coin.SoTypeList()
    coin.SoType.getAllDerivedFrom(coin.SoFieldContainer.getClassTypeId(), types)
    names = set()
    for i in range(types.getLength()):
        n = types[i].getName().getString()
        if n.startswith("So") and not hasattr(coin, n) and n not in COIN_UNWRAPPED:
            names.add(n)
    return sorted(names)
