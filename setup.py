"""pyproject.toml holds relviz's metadata; this only keeps Python's caches out of the sdist, which
grafts tests/, docs/ … whole (MANIFEST.in). MANIFEST.in's `global-exclude` would warn on every clean
clone, where there are none to exclude ("no previously-included files matching"); this does not."""

from setuptools import setup
from setuptools.command.egg_info import egg_info, manifest_maker


class ManifestWithoutCaches(manifest_maker):
    def prune_file_list(self):
        super().prune_file_list()
        self.filelist.exclude_pattern(r"(^|/)__pycache__/", is_regex=True)
        self.filelist.exclude_pattern(r"\.py[cod]$", is_regex=True)


class EggInfoWithoutCaches(egg_info):
    def find_sources(self):  # egg_info's own, with the manifest maker above
        import setuptools.command.egg_info as module

        module.manifest_maker, original = ManifestWithoutCaches, module.manifest_maker
        try:
            super().find_sources()
        finally:
            module.manifest_maker = original


setup(cmdclass={"egg_info": EggInfoWithoutCaches})
