#!/usr/bin/python3
"""Look at one record of a 2D explicit cut without ParaView.

usage:
  contrib/plot_cut.py OUTPUT_DIR RECORD [RECORD ...] [--png FILE]
                      [--window XMIN XMAX] [--back-rake 20]
                      [--chamfer 0.4064e-3] [--chamfer-angle 45]

OUTPUT_DIR is the output directory of a 2D run with polynomial degree 1 and
VTU visualization (solution_NNNNN.*.vtu, particles_NNNNN.vtu, forces.csv);
RECORD is the step of a forces.csv row that wrote a solution file (every
'Output/Visualization interval' rows). The cutter's lowest point is at the
row's cutter_x_m and depth_m. For each record it prints the crushed pile's
measures (nan where there is nothing to measure):

  Fc       the cutting force, mean of the forces.csv rows within 0.15 mm
           of the record's cutter position, N;
  discs    the crushed particles alive;
  front    the largest disc centre x ahead of the cutter's lowest point, mm;
  lid      the share of 0.1 mm columns from 0.5 mm ahead of the lowest point
           to the pile's front that hold a surviving rock point above
           y = -0.5 mm: the rock that covers the pile (intact, or a chip
           lifted above it that is still attached);
  floor    the highest surviving rock point within 0.1 mm of the lowest
           point's x, mm (y = 0 is the original surface);
  front_sxx  the mean sigma_xx of the surviving cells whose centres lie
           from 0.1 mm behind to 0.25 mm beyond the farthest disc's edge,
           between the depth of cut and 0.2 mm below the surface, MPa.

With --png (one record only) it draws the surviving cells in their current
shape coloured by the equivalent plastic strain, the discs and the cutter's
profile over x = XMIN to XMAX mm (default: from 2 mm behind to 4.5 mm
ahead of the lowest point; sharp corners; the lowest point taken at the
chamfer's heel, as for every chamfer angle below 90 deg - back-rake). The
cutter options are the prm's Cutter entries in SI units and degrees
(defaults: prm/paper_fem_2d.prm). Needs python3-matplotlib only for --png.
"""
import argparse
import base64
import csv
import glob
import math
import re
import struct
import zlib


def vtu_arrays(path):
    """The binary, zlib-compressed DataArrays of a VTU file deal.II wrote."""
    text = open(path).read()
    arrays = {}
    pattern = (r'<DataArray type="(\w+)"(?: Name="(\w+)")?'
               r'(?: NumberOfComponents="(\d+)")? format="binary">\s*(\S+)\s*'
               r'</DataArray>')
    for m in re.finditer(pattern, text):
        kind, name, components, data = m.groups()
        # vtkZLibDataCompressor: a base64 header of uint32 [blocks, block
        # size, last block size, compressed sizes...], then the blocks.
        n_blocks = struct.unpack('<I', base64.b64decode(data[:8])[:4])[0]
        header_chars = 4 * -(-4 * (3 + n_blocks) // 3)
        sizes = struct.unpack('<%dI' % (3 + n_blocks),
                              base64.b64decode(data[:header_chars]))[3:]
        blocks = base64.b64decode(data[header_chars:])
        raw, start = b'', 0
        for size in sizes:
            raw += zlib.decompress(blocks[start:start + size])
            start += size
        code = {'Float32': 'f', 'Float64': 'd', 'Int32': 'i', 'UInt8': 'B'}[kind]
        values = struct.unpack('<%d%s' % (len(raw) // struct.calcsize(code),
                                          code), raw)
        n = int(components) if components else 1
        arrays[name or 'Points'] = [values[i:i + n]
                                    for i in range(0, len(values), n)]
    return arrays


def surviving_cells(directory, record):
    """Live cells: vertex positions (m), mean plastic strain, sigma_xx (Pa)."""
    cells = []
    for path in sorted(glob.glob(f'{directory}/solution_{record:05d}.*.vtu')):
        a = vtu_arrays(path)
        points, u = a['Points'], a['displacement']
        if len(points) != 4 * len(a['offsets']):
            raise SystemExit(f'{path}: not 4 points per cell (degree 1, 2D)')
        eroded, sxx = a['eroded'], a['stress_xx']
        strain = a['equivalent_plastic_strain']
        for c in range(len(points) // 4):
            if eroded[4 * c][0] > 0.5:
                continue
            corners = [4 * c, 4 * c + 1, 4 * c + 3, 4 * c + 2]
            xy = [(points[i][0] + u[i][0], points[i][1] + u[i][1])
                  for i in corners]
            cells.append((xy, sum(strain[i][0] for i in corners) / 4,
                          sum(sxx[i][0] for i in corners) / 4))
    return cells


def discs(directory, record):
    """Centres (m) and radii (m) of the crushed particles of a record."""
    try:
        a = vtu_arrays(f'{directory}/particles_{record:05d}.vtu')
    except FileNotFoundError:
        return []
    if 'Points' not in a:  # a record without discs has empty arrays
        return []
    return [(p[0], p[1], r[0]) for p, r in zip(a['Points'], a['radius'])]


def front_stress(cells, particles, depth):
    """The mean sigma_xx (Pa) at the pile's front, as the module doc says."""
    edge = max((p[0] + p[2] for p in particles), default=-math.inf)
    stresses = []
    for xy, _, sxx in cells:
        x = sum(p[0] for p in xy) / 4
        y = sum(p[1] for p in xy) / 4
        if edge - 0.1e-3 < x < edge + 0.25e-3 and -depth < y < -0.2e-3:
            stresses.append(sxx)
    return sum(stresses) / len(stresses) if stresses else float('nan')


def pile_measures(row, rows, cells, particles):
    """The measures the module doc describes, but the front stress."""
    x_c = float(row['cutter_x_m'])
    near = [float(r['Fc_N']) for r in rows
            if r['Fc_N'] != '' and abs(float(r['cutter_x_m']) - x_c) < 0.15e-3]
    front = max((p[0] for p in particles), default=float('nan'))
    start = x_c + 0.5e-3
    n_columns = int((front - start) / 1e-4) if front > start else 0
    covered, under = set(), []
    for xy, _, _ in cells:
        for x, y in xy:
            if abs(x - x_c) < 0.1e-3:
                under.append(y)
            if y > -0.5e-3 and start <= x < front:
                covered.add(int((x - start) / 1e-4))
    lid = (len([k for k in covered if k < n_columns]) / n_columns
           if n_columns else float('nan'))
    floor = max(under) if under else float('nan')
    return x_c, sum(near) / len(near), len(particles), front - x_c, lid, floor


def cutter_profile(x_c, depth, rake, chamfer, chamfer_angle, top=1e-3):
    """The 2D cutter's profile near its edge: flank, chamfer, face (m)."""
    c_axial = chamfer
    c_radial = chamfer / math.tan(chamfer_angle) if chamfer > 0 else 0
    low = (x_c, -depth)
    edge = (x_c + c_axial * math.cos(rake) + c_radial * math.sin(rake),
            -depth - c_axial * math.sin(rake) + c_radial * math.cos(rake))
    face_top = (edge[0] + (top - edge[1]) * math.tan(rake), top)
    back = (x_c - 4e-3 * math.cos(rake), -depth + 4e-3 * math.sin(rake))
    return [back, low, edge, face_top, (back[0], top)]


def draw(path, cells, particles, outline, x_range, depth, title):
    """Write the picture of one record to @p path."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle, Polygon
    mm = 1e3
    fig, ax = plt.subplots(figsize=(9 * (x_range[1] - x_range[0]) / 6.5, 4))
    rock = PatchCollection(
        [Polygon([(x * mm, y * mm) for x, y in xy]) for xy, _, _ in cells],
        cmap='viridis', edgecolor='k', linewidth=0.2)
    rock.set_array([s for _, s, _ in cells])
    rock.set_clim(0, 0.6)
    ax.add_collection(rock)
    fig.colorbar(rock, ax=ax, label='equivalent plastic strain', shrink=0.8)
    ax.add_collection(PatchCollection(
        [Circle((x * mm, y * mm), r * mm) for x, y, r in particles],
        facecolor='orange', edgecolor='r', linewidth=0.3, alpha=0.8))
    ax.add_patch(Polygon([(x * mm, y * mm) for x, y in outline],
                         facecolor='0.7', edgecolor='k', zorder=5))
    ax.axhline(-depth * mm, color='r', ls=':', lw=0.8)
    ax.set_xlim(*x_range)
    ax.set_ylim(-depth * mm - 1.3, 1)
    ax.set_aspect('equal')
    ax.set_xlabel('x (mm)')
    ax.set_ylabel('y (mm)')
    ax.set_title(title)
    fig.savefig(path, dpi=75, bbox_inches='tight')


def main():
    """Print the measures of each record; draw one with --png."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('directory')
    parser.add_argument('records', type=int, nargs='+')
    parser.add_argument('--png')
    parser.add_argument('--window', type=float, nargs=2)
    parser.add_argument('--back-rake', type=float, default=20)
    parser.add_argument('--chamfer', type=float, default=0.4064e-3)
    parser.add_argument('--chamfer-angle', type=float, default=45)
    args = parser.parse_args()
    if args.png and len(args.records) != 1:
        parser.error('--png draws one record')
    rows = list(csv.DictReader(open(f'{args.directory}/forces.csv')))
    by_step = {int(r['step']): r for r in rows}
    print('record   x_mm   Fc_N  discs  front_mm   lid  floor_mm  front_sxx')
    for record in args.records:
        cells = surviving_cells(args.directory, record)
        if not cells:
            parser.error(f'no solution_{record:05d}.*.vtu in {args.directory}')
        if record not in by_step:
            parser.error(f'no row of step {record} in forces.csv')
        row, depth = by_step[record], float(by_step[record]['depth_m'])
        particles = discs(args.directory, record)
        x_c, fc, n, front, lid, floor = pile_measures(row, rows, cells,
                                                      particles)
        sxx = front_stress(cells, particles, depth)
        print(f'{record:6d} {x_c * 1e3:6.2f} {fc:6.0f} {n:6d} {front * 1e3:9.2f}'
              f' {lid:5.2f} {floor * 1e3:9.2f} {sxx / 1e6:10.0f}')
        if args.png:
            outline = cutter_profile(x_c, depth,
                                     math.radians(args.back_rake),
                                     args.chamfer,
                                     math.radians(args.chamfer_angle))
            x_range = args.window or (x_c * 1e3 - 2, x_c * 1e3 + 4.5)
            draw(args.png, cells, particles, outline, x_range, depth,
                 f'record {record}, cutter at x = {x_c * 1e3:.2f} mm')


if __name__ == '__main__':
    main()
