"""A batch-replay dataset on the shared real maps: simulated walks on the HCU plans, the OSM APB, the SIST DXF
and the Microsoft mall, plus the shared real walks that have a map, and their manifest.

    .venv/bin/python bench/make_batch_dataset.py OUT [--walks 200] [--seed 2026] [--cache DIR]

The maps, their graphs and the routes are those of bench/replay_anywhere.py (imported, not copied): the
simulated walks are core.simulate (what pednav:simulatewalk runs) along shortest mesh routes between random
points 60–150 m apart on one level, walker height / step scale / hand misalignment drawn per walk, with their
exact reference track; ``--walks`` of them, shared equally by the four maps.  Each map's graph is the one its
default replay uses (portal, else mesh), written to ``OUT/graphs/<map>.gpkg`` (layer ``edges``); the walks are
PedNav CSV folders in ``OUT/walks/<map>/``.  The real walks (HCU Zero2four with its per-step ground truth, the two
MS site1 traces with their waypoints) stay in ../shared/data: the manifest names them by absolute path.  The
IPIN 2023 logs are left out (no map).  ``OUT/manifest.csv`` lists them all for bench/batch_replay.py
``--manifest`` and ``python -m pednav.core.batch``.  Needs ../shared/data.
"""

import argparse
import csv
import numbers
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
if "pednav" not in sys.modules:  # run as a script, not imported: bench/_paths.py puts pednav on sys.path
    import _paths  # noqa: F401

from pednav.bench import replay_anywhere as anywhere  # noqa: E402
from pednav.bench import replay_realdata as realdata  # noqa: E402
from pednav.core.traces import write_pednav_csv  # noqa: E402


def write_edges_gpkg(graph, path):
    """The edge layer of ``graph`` (public schema, its CRS) as layer ``edges`` of a new GeoPackage, through OGR
    (what the batch's workers read); returns the manifest's ``file|layername=edges``."""
    from osgeo import ogr, osr

    ogr.UseExceptions()
    edges = graph.edge_features()
    srs = osr.SpatialReference()
    srs.SetFromUserInput(str(edges.crs))
    srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.unlink(missing_ok=True)
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    layer = ds.CreateLayer("edges", srs, ogr.wkbLineString)
    names = list(edges.features[0].attributes)
    for name in names:
        value = next((f.attributes[name] for f in edges if f.attributes.get(name) is not None), "")
        kind = next(k for t, k in ((bool, ogr.OFTInteger), (numbers.Integral, ogr.OFTInteger64),
                                   (numbers.Real, ogr.OFTReal), (object, ogr.OFTString)) if isinstance(value, t))
        layer.CreateField(ogr.FieldDefn(name, kind))
    ds.StartTransaction()
    for f in edges:
        feature = ogr.Feature(layer.GetLayerDefn())
        for i, name in enumerate(names):
            value = f.attributes.get(name)
            if value is not None:
                feature.SetField(i, value.item() if hasattr(value, "item") else value)  # numpy scalars too
        feature.SetGeometry(ogr.CreateGeometryFromWkb(f.geometry.wkb))
        layer.CreateFeature(feature)
    ds.CommitTransaction()
    ds = None
    return f"{path}|layername=edges"


def real_walk_rows(graphs):
    """Manifest rows of the shared real walks that have a map (paths absolute, in ../shared/data)."""
    hcu, ms = realdata.HCU, realdata.MS
    rows = [{"name": "real/HCU Zero2four", "trace": str(hcu / "SensorLog" / "Zero2fourExperiment"),
             "edges": graphs["HCU"], "reference": str(hcu / "GroundTruthZero2Four.csv")}]
    rows += [{"name": f"real/MS site1 {p.stem}", "trace": str(p), "edges": graphs["MS mall"], "reference": ""}
             for p in sorted((ms / "path_data_files").glob("*.txt"))]
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--walks", type=int, default=200, help="simulated walks, shared by the four maps")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--cache", type=Path, default=Path(tempfile.gettempdir()) / "pednav-bench-cache",
                    help="graph cache of bench/replay_anywhere.py")
    args = ap.parse_args()
    if not realdata.DATA.is_dir():
        sys.exit(f"the shared data are needed: {realdata.DATA} not found")
    out = args.out.resolve()
    graphs, rows = {}, []
    for k, name in enumerate(anywhere.SITES):
        t0 = time.perf_counter()
        site = anywhere.load_site(name, args.cache)
        slug = name.replace(" ", "_")
        edges = write_edges_gpkg(site.graphs[site.default_kind], out / "graphs" / f"{slug}.gpkg")
        graphs[name] = str(Path(edges).relative_to(out))  # the manifest's paths: relative to its folder
        count = args.walks // len(anywhere.SITES) + (k < args.walks % len(anywhere.SITES))
        for i, walk in enumerate(anywhere.simulated_walks(site, count, args.seed + k, every=1)):
            folder = out / "walks" / slug / f"{i:03d}"
            write_pednav_csv(walk.trace, folder)
            rows.append({"name": f"sim/{slug}/{i:03d}", "trace": str(folder.relative_to(out)),
                         "edges": graphs[name], "reference": ""})
        print(f"{name}: {site.default_kind} graph ({site.graphs[site.default_kind].n_edges} edges), {count} "
              f"simulated walks in {time.perf_counter() - t0:.0f} s", flush=True)
    rows += real_walk_rows(graphs)
    with open(out / "manifest.csv", "w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, ["name", "trace", "edges", "reference"])
        writer.writeheader()
        writer.writerows(rows)
    print(f"{len(rows)} walks ({args.walks} simulated) in {out / 'manifest.csv'}")


if __name__ == "__main__":
    main()
