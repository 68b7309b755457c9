// One pass of a stable least-significant-digit radix sort of (key, value) pairs by key,
// 8 bits per pass (gpu_radix_sort.rs records the passes). The pairs to sort are the first
// min(counts[count_index], capacity) of `source`. `histogram` counts each block's digits
// (256 pairs per block) into `histograms[digit · block_count + block]`; the host scans
// that table (gpu_exclusive_scan.wgsl), so each entry becomes where the block's pairs of
// that digit start; `scatter` moves each pair there, after the pairs of its block with
// the same digit that come before it: pairs with equal digits keep their order, so the
// sort is stable and its result does not depend on the GPU's scheduling.

struct RadixPass {
    capacity: u32,
    block_count: u32,
    shift: u32,
    count_index: u32,
}

@group(0) @binding(0) var<uniform> radix: RadixPass;
@group(0) @binding(1) var<storage, read> counts: array<u32>;
@group(0) @binding(2) var<storage, read> source: array<vec2<u32>>;
@group(0) @binding(3) var<storage, read_write> destination: array<vec2<u32>>;
@group(0) @binding(4) var<storage, read_write> histograms: array<u32>;

const RADIX_BLOCK: u32 = 256u;
// A digit no pair has: the lanes past the last pair.
const NO_DIGIT: u32 = 256u;

var<workgroup> digit_counts: array<atomic<u32>, 256>;
var<workgroup> digits: array<u32, 256>;

fn pair_count() -> u32 {
    return min(counts[radix.count_index], radix.capacity);
}

@compute @workgroup_size(256)
fn histogram(
    @builtin(local_invocation_index) lane: u32,
    @builtin(workgroup_id) group: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
) {
    let block = group.y * groups.x + group.x;
    atomicStore(&digit_counts[lane], 0u);
    workgroupBarrier();
    let index = block * RADIX_BLOCK + lane;
    if (index < pair_count()) {
        atomicAdd(&digit_counts[(source[index].x >> radix.shift) & 255u], 1u);
    }
    workgroupBarrier();
    if (block < radix.block_count) {
        histograms[lane * radix.block_count + block] = atomicLoad(&digit_counts[lane]);
    }
}

@compute @workgroup_size(256)
fn scatter(
    @builtin(local_invocation_index) lane: u32,
    @builtin(workgroup_id) group: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
) {
    let block = group.y * groups.x + group.x;
    let index = block * RADIX_BLOCK + lane;
    let inside = index < pair_count() && block < radix.block_count;
    var pair = vec2<u32>(0u);
    var digit = NO_DIGIT;
    if (inside) {
        pair = source[index];
        digit = (pair.x >> radix.shift) & 255u;
    }
    digits[lane] = digit;
    workgroupBarrier();
    if (inside) {
        var rank = 0u;
        for (var j = 0u; j < lane; j++) {
            rank += select(0u, 1u, digits[j] == digit);
        }
        destination[histograms[digit * radix.block_count + block] + rank] = pair;
    }
}
