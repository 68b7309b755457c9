//! One WGSL module's compute entry points over one explicit bind group layout (bindings
//! 0, 1, 2, … in order, each a uniform or a storage buffer), so that every entry point of
//! a stage takes the same bind group.

use std::borrow::Cow;

/// What a binding of a [`ComputeStage`] holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StageBinding {
    /// A uniform buffer.
    Uniform,
    /// A storage buffer the stage only reads.
    Read,
    /// A storage buffer the stage writes.
    ReadWrite,
}

/// The compiled entry points of one module.
pub struct ComputeStage {
    layout: wgpu::BindGroupLayout,
    pipelines: Vec<(&'static str, wgpu::ComputePipeline)>,
    label: &'static str,
}

impl ComputeStage {
    /// Compiles `entry_points` of `source` over `bindings` on `device`.
    pub fn new(
        device: &wgpu::Device,
        label: &'static str,
        source: &'static str,
        bindings: &[StageBinding],
        entry_points: &[&'static str],
    ) -> ComputeStage {
        let entries: Vec<wgpu::BindGroupLayoutEntry> = bindings
            .iter()
            .enumerate()
            .map(|(binding, kind)| wgpu::BindGroupLayoutEntry {
                binding: binding as u32,
                visibility: wgpu::ShaderStages::COMPUTE,
                ty: wgpu::BindingType::Buffer {
                    ty: match kind {
                        StageBinding::Uniform => wgpu::BufferBindingType::Uniform,
                        StageBinding::Read => wgpu::BufferBindingType::Storage { read_only: true },
                        StageBinding::ReadWrite => {
                            wgpu::BufferBindingType::Storage { read_only: false }
                        }
                    },
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            })
            .collect();
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &entries,
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(label),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(source)),
        });
        let pipelines = entry_points
            .iter()
            .map(|&entry| {
                let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(label),
                    layout: Some(&pipeline_layout),
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    cache: None,
                });
                (entry, pipeline)
            })
            .collect();
        ComputeStage {
            layout,
            pipelines,
            label,
        }
    }

    /// The pipeline of entry point `name` (one given to [`ComputeStage::new`]).
    pub fn pipeline(&self, name: &str) -> &wgpu::ComputePipeline {
        let found = self.pipelines.iter().find(|(entry, _)| *entry == name);
        &found
            .unwrap_or_else(|| unreachable!("{}: no entry point {name}", self.label))
            .1
    }

    /// The bind group of `resources` at bindings 0, 1, 2, ….
    pub fn bind_group(
        &self,
        device: &wgpu::Device,
        resources: &[wgpu::BindingResource],
    ) -> wgpu::BindGroup {
        let entries: Vec<wgpu::BindGroupEntry> = resources
            .iter()
            .enumerate()
            .map(|(binding, resource)| wgpu::BindGroupEntry {
                binding: binding as u32,
                resource: resource.clone(),
            })
            .collect();
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(self.label),
            layout: &self.layout,
            entries: &entries,
        })
    }

    /// Records entry point `name` over `groups` (x, y) workgroups with `bind_group`.
    pub fn dispatch(
        &self,
        pass: &mut wgpu::ComputePass,
        name: &str,
        bind_group: &wgpu::BindGroup,
        groups: (u32, u32),
    ) {
        pass.set_pipeline(self.pipeline(name));
        pass.set_bind_group(0, bind_group, &[]);
        pass.dispatch_workgroups(groups.0, groups.1, 1);
    }

    /// Records entry point `name` with the workgroups at `offset` of `arguments` (three
    /// u32: x, y, z, written by an earlier pass).
    pub fn dispatch_indirect(
        &self,
        pass: &mut wgpu::ComputePass,
        name: &str,
        bind_group: &wgpu::BindGroup,
        arguments: &wgpu::Buffer,
        offset: u64,
    ) {
        pass.set_pipeline(self.pipeline(name));
        pass.set_bind_group(0, bind_group, &[]);
        pass.dispatch_workgroups_indirect(arguments, offset);
    }
}

/// The (x, y) workgroups, each at most `dimension`, covering `groups` workgroups (at least
/// one).
pub fn groups_2d(groups: u64, dimension: u32) -> (u32, u32) {
    let groups = groups.max(1);
    let x = groups.min(dimension.max(1) as u64);
    (x as u32, groups.div_ceil(x) as u32)
}
