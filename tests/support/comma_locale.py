"""A comma-decimal locale for the tests that hold the tools' output to the same bytes under one
(the pipes-and-locale test, lut-export's determinism): de_DE.UTF-8 from `locale -a`, else built
with `localedef -i de_DE -f UTF-8` into a scratch directory that LOCPATH points at. A test never
skips for want of one: where neither works it fails with the reason and the install hint."""
import os
import shutil
import subprocess
import sys

INSTALL_HINT = ("install Debian's locales package and make de_DE.UTF-8 (share/quickstart.sh does both "
                "as root)")


def without_locale(extra=None):
    """os.environ without any locale or dutycycle variable, LC_ALL=C, plus `extra`."""
    env = {k: v for k, v in os.environ.items()
           if not (k.startswith("LC_") or k in ("LANG", "LANGUAGE", "LOCPATH") or k.startswith("DUTYCYCLE_"))}
    env["LC_ALL"] = "C"
    env.update(extra or {})
    return env


def decimal_point(env):
    """The decimal point a C program sees after setlocale(LC_ALL, "") in `env`, or None."""
    probe = ("import locale, sys\n"
             "try:\n    locale.setlocale(locale.LC_ALL, '')\nexcept locale.Error:\n    sys.exit(3)\n"
             "print(locale.localeconv()['decimal_point'])\n")
    result = subprocess.run([sys.executable, "-c", probe], capture_output=True, env=env, timeout=30)
    return result.stdout.decode().strip() if result.returncode == 0 else None


def installed_de_locale():
    try:
        listed = subprocess.run(["locale", "-a"], capture_output=True, env=without_locale(), timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    for name in listed.stdout.decode("utf-8", "replace").split():
        if name.lower().replace("utf-8", "utf8") == "de_de.utf8":
            return name
    return None


def comma_locale(tmp, build=False):
    """(environment overrides, description) of a comma-decimal locale; builds one under `tmp`
    where none is installed (or always, with build). Raises RuntimeError with the reason."""
    problems = []
    name = None if build else installed_de_locale()
    if name:
        env = {"LC_ALL": name, "LANG": name}
        if decimal_point(without_locale(env)) == ",":
            return env, "installed %s" % name
        problems.append("the installed %s has no decimal comma" % name)
    else:
        problems.append("asked to build one" if build else "no de_DE.UTF-8 in `locale -a`")
    directory = os.path.join(tmp, "locales")
    os.makedirs(directory, exist_ok=True)
    localedef = shutil.which("localedef")
    if localedef is None:
        raise RuntimeError("; ".join(problems + ["no localedef on PATH to build one (%s)" % INSTALL_HINT]))
    built = subprocess.run([localedef, "-i", "de_DE", "-f", "UTF-8", os.path.join(directory, "de_DE.UTF-8")],
                           capture_output=True, env=without_locale(), timeout=120)
    env = {"LOCPATH": directory, "LC_ALL": "de_DE.UTF-8", "LANG": "de_DE.UTF-8"}
    if built.returncode not in (0, 1):  # 1: warnings only, the locale is written
        problems.append("localedef -i de_DE -f UTF-8 %s/de_DE.UTF-8 failed (exit %d): %s"
                        % (directory, built.returncode, built.stderr.decode(errors="replace").strip()[:300]))
    point = decimal_point(without_locale(env))
    if point == ",":
        return env, "de_DE.UTF-8 built with localedef under LOCPATH=%s" % directory
    problems.append("the built locale gives decimal point %r, not ',' (%s)" % (point, INSTALL_HINT))
    raise RuntimeError("; ".join(problems))
