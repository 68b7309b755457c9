//! A device without a window, for tests, examples, offline renders and benchmarks. An
//! engine passes its own device instead.

use crate::runtime_error::RuntimeError;

/// A device and queue on the first adapter wgpu finds.
pub struct HeadlessGpu {
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// What the adapter is (name, backend, driver).
    pub adapter_info: wgpu::AdapterInfo,
}

impl HeadlessGpu {
    /// Whether the adapter renders in software (llvmpipe, lavapipe, WARP): its times are
    /// good for ratios only.
    pub fn is_software(&self) -> bool {
        self.adapter_info.device_type == wgpu::DeviceType::Cpu
    }

    /// `NAME (BACKEND, DEVICE TYPE, DRIVER)`.
    pub fn describe(&self) -> String {
        let info = &self.adapter_info;
        format!(
            "{} ({:?}, {:?}, {} {})",
            info.name, info.backend, info.device_type, info.driver, info.driver_info
        )
    }
}

/// The adapter's device with its own limits and, when offered, `FLOAT32_BLENDABLE` and the
/// timestamp queries [`super::frame_timing`] uses;
/// `Ok(None)` when wgpu finds no adapter at all.
pub async fn request_headless_gpu() -> Result<Option<HeadlessGpu>, RuntimeError> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
    let adapter = match instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            ..Default::default()
        })
        .await
    {
        Ok(adapter) => adapter,
        Err(_) => return Ok(None),
    };
    let (device, queue) = adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some("flarefit headless"),
            required_features: adapter.features()
                & (wgpu::Features::FLOAT32_BLENDABLE
                    | wgpu::Features::TIMESTAMP_QUERY
                    | wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS),
            required_limits: adapter.limits(),
            ..Default::default()
        })
        .await
        .map_err(|error| RuntimeError::Gpu(format!("request_device: {error}")))?;
    Ok(Some(HeadlessGpu {
        device,
        queue,
        adapter_info: adapter.get_info(),
    }))
}
