// The indirect dispatch sizes of the GPU-resident tiled frame (tiled_frame.rs), from the
// counts the previous passes left (run after each of them; counts not yet known are 0):
// 12 bytes (x, y, z workgroups) per entry. 0: one invocation per kept quad (64 wide);
// 1: one per coarse entry (64 wide); 2: one radix block per 256 coarse entries; 3: one
// radix block per 256 fine entries; 4: one per fine entry (64 wide); 5: the shading pass,
// one workgroup per fine tile, or none when a bin buffer overflowed (counts[3] then has
// bit 0 for coarse, bit 1 for fine).

struct Arguments {
    coarse_capacity: u32,
    fine_capacity: u32,
    fine_columns: u32,
    fine_rows: u32,
    max_groups: u32,
    padding0: u32,
    padding1: u32,
    padding2: u32,
}

@group(0) @binding(0) var<uniform> arguments: Arguments;
@group(0) @binding(1) var<storage, read_write> counts: array<u32>;
@group(0) @binding(2) var<storage, read_write> dispatches: array<u32>;

fn write_groups(entry: u32, invocations: u32, width: u32) {
    let groups = (invocations + width - 1u) / width;
    let x = min(groups, arguments.max_groups);
    var y = 1u;
    if (x > 0u) {
        y = (groups + x - 1u) / x;
    }
    dispatches[3u * entry] = x;
    dispatches[3u * entry + 1u] = y;
    dispatches[3u * entry + 2u] = 1u;
}

@compute @workgroup_size(1)
fn main() {
    let coarse = min(counts[1], arguments.coarse_capacity);
    let fine = min(counts[2], arguments.fine_capacity);
    write_groups(0u, counts[0], 64u);
    write_groups(1u, coarse, 64u);
    write_groups(2u, coarse, 256u);
    write_groups(3u, fine, 256u);
    write_groups(4u, fine, 64u);
    let overflow = select(0u, 1u, counts[1] > arguments.coarse_capacity)
        | select(0u, 2u, counts[2] > arguments.fine_capacity);
    counts[3] = overflow;
    let shade = overflow == 0u;
    dispatches[15] = select(0u, arguments.fine_columns, shade);
    dispatches[16] = select(0u, arguments.fine_rows, shade);
    dispatches[17] = 1u;
}
