"""The site's geomagnetic field for the session form: the core's model (app.core.site).

The values only prefill the form; the operator can always type the lab's own, and
without pygeomag the form simply starts empty.
"""

from __future__ import annotations

from ..core.site import SiteField, decimal_year, site_field

__all__ = ["SiteField", "decimal_year", "site_field"]
