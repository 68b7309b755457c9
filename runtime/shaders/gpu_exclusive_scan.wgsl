// One level of a GPU exclusive prefix sum over u32 (gpu_exclusive_scan.rs records the
// levels): `scan_blocks` turns every block of 256 values of `data` into its exclusive
// prefix sum in place and writes the block's total to `sums`; the host scans `sums` the
// same way (level by level until one block is left, whose total is the sum of
// everything), then `add_block_offsets` adds each block's scanned offset back. Sums
// saturate at 0xffffffff, so a total past u32 reads as larger than any capacity.
// Workgroups of a 2D dispatch are flattened (block = y · groups.x + x).

struct ScanLevel {
    length: u32,
    block_count: u32,
    padding0: u32,
    padding1: u32,
}

@group(0) @binding(0) var<uniform> level: ScanLevel;
@group(0) @binding(1) var<storage, read_write> data: array<u32>;
@group(0) @binding(2) var<storage, read_write> sums: array<u32>;

const SCAN_BLOCK: u32 = 256u;

var<workgroup> partial: array<u32, 256>;

fn saturating_add(a: u32, b: u32) -> u32 {
    return select(a + b, 0xffffffffu, b > 0xffffffffu - a);
}

@compute @workgroup_size(256)
fn scan_blocks(
    @builtin(local_invocation_index) lane: u32,
    @builtin(workgroup_id) group: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
) {
    let block = group.y * groups.x + group.x;
    let index = block * SCAN_BLOCK + lane;
    var value = 0u;
    if (index < level.length) {
        value = data[index];
    }
    partial[lane] = value;
    workgroupBarrier();
    for (var offset = 1u; offset < SCAN_BLOCK; offset = offset * 2u) {
        var add = 0u;
        if (lane >= offset) {
            add = partial[lane - offset];
        }
        workgroupBarrier();
        partial[lane] = saturating_add(partial[lane], add);
        workgroupBarrier();
    }
    if (index < level.length) {
        data[index] = partial[lane] - value;
    }
    if (lane == SCAN_BLOCK - 1u && block < level.block_count) {
        sums[block] = partial[lane];
    }
}

@compute @workgroup_size(256)
fn add_block_offsets(
    @builtin(local_invocation_index) lane: u32,
    @builtin(workgroup_id) group: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
) {
    let block = group.y * groups.x + group.x;
    let index = block * SCAN_BLOCK + lane;
    if (index < level.length && block < level.block_count) {
        data[index] = saturating_add(data[index], sums[block]);
    }
}
