//! Basic representations of WGSL syntactic elements, such as enums, operators, and
//! context-dependent names.

use std::{fmt::Display, str::FromStr};

#[cfg(feature = "serde")]
use serde::{Deserialize, Serialize};
#[cfg(feature = "tokrepr")]
use tokrepr::TokRepr;

// ------------
// ENUMERATIONS
// ------------
// reference: <https://www.w3.org/TR/WGSL/#enumeration-types>

/// Address space enumeration.
///
/// Reference: <https://www.w3.org/TR/WGSL/#address-spaces>
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AddressSpace {
    Function,
    Private,
    Workgroup,
    Uniform,
    Storage,
    Handle, // the handle address space cannot be spelled in WGSL.
    Immediate,
    #[cfg(feature = "naga-ext")]
    TaskPayload,
    /// Ray tracing pipeline payload, passed to `traceRay`.
    #[cfg(feature = "naga-ext")]
    RayPayload,
    /// Ray tracing pipeline payload, received by entry points invoked by `traceRay`.
    ///
    /// An entry point may reference at most one variable in this address space.
    #[cfg(feature = "naga-ext")]
    IncomingRayPayload,
}

impl AddressSpace {
    pub fn default_access_mode(&self) -> AccessMode {
        match self {
            AddressSpace::Function => AccessMode::ReadWrite,
            AddressSpace::Private => AccessMode::ReadWrite,
            AddressSpace::Workgroup => AccessMode::ReadWrite,
            AddressSpace::Uniform => AccessMode::Read,
            AddressSpace::Storage => AccessMode::Read,
            AddressSpace::Handle => AccessMode::Read,
            AddressSpace::Immediate => AccessMode::Read,
            #[cfg(feature = "naga-ext")]
            AddressSpace::TaskPayload => AccessMode::ReadWrite,
            #[cfg(feature = "naga-ext")]
            AddressSpace::RayPayload | AddressSpace::IncomingRayPayload => AccessMode::ReadWrite,
        }
    }
}

/// Memory access mode enumeration.
///
/// Reference: <https://www.w3.org/TR/WGSL/#access-mode>
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AccessMode {
    Read,
    Write,
    ReadWrite,
    #[cfg(feature = "naga-ext")]
    Atomic,
}

/// Texel format enumeration.
///
/// Reference: <https://www.w3.org/TR/WGSL/#texel-format>
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TexelFormat {
    Rgba8Unorm,
    Rgba8Snorm,
    Rgba8Uint,
    Rgba8Sint,
    Rgba16Uint,
    Rgba16Sint,
    Rgba16Float,
    R32Uint,
    R32Sint,
    R32Float,
    Rg32Uint,
    Rg32Sint,
    Rg32Float,
    Rgba32Uint,
    Rgba32Sint,
    Rgba32Float,
    Bgra8Unorm,
    #[cfg(feature = "naga-ext")]
    R8Unorm,
    #[cfg(feature = "naga-ext")]
    R8Snorm,
    #[cfg(feature = "naga-ext")]
    R8Uint,
    #[cfg(feature = "naga-ext")]
    R8Sint,
    #[cfg(feature = "naga-ext")]
    R16Unorm,
    #[cfg(feature = "naga-ext")]
    R16Snorm,
    #[cfg(feature = "naga-ext")]
    R16Uint,
    #[cfg(feature = "naga-ext")]
    R16Sint,
    #[cfg(feature = "naga-ext")]
    R16Float,
    #[cfg(feature = "naga-ext")]
    Rg8Unorm,
    #[cfg(feature = "naga-ext")]
    Rg8Snorm,
    #[cfg(feature = "naga-ext")]
    Rg8Uint,
    #[cfg(feature = "naga-ext")]
    Rg8Sint,
    #[cfg(feature = "naga-ext")]
    Rg16Unorm,
    #[cfg(feature = "naga-ext")]
    Rg16Snorm,
    #[cfg(feature = "naga-ext")]
    Rg16Uint,
    #[cfg(feature = "naga-ext")]
    Rg16Sint,
    #[cfg(feature = "naga-ext")]
    Rg16Float,
    #[cfg(feature = "naga-ext")]
    Rgb10a2Uint,
    #[cfg(feature = "naga-ext")]
    Rgb10a2Unorm,
    #[cfg(feature = "naga-ext")]
    Rg11b10Ufloat,
    #[cfg(feature = "naga-ext")]
    R64Uint,
    #[cfg(feature = "naga-ext")]
    Rgba16Unorm,
    #[cfg(feature = "naga-ext")]
    Rgba16Snorm,
}

/// Acceleration structure flags (naga extension)
#[cfg(feature = "naga-ext")]
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AccelerationStructureTag {
    VertexReturn,
}

/// One of the predeclared enumerants.
///
/// Reference: <https://www.w3.org/TR/WGSL/#predeclared-enumerants>
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Enumerant {
    AccessMode(AccessMode),
    AddressSpace(AddressSpace),
    TexelFormat(TexelFormat),
    #[cfg(feature = "naga-ext")]
    AccelerationStructureTag(AccelerationStructureTag),
}

impl FromStr for Enumerant {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let res = AccessMode::from_str(s)
            .map(Enumerant::AccessMode)
            .or_else(|()| AddressSpace::from_str(s).map(Enumerant::AddressSpace))
            .or_else(|()| TexelFormat::from_str(s).map(Enumerant::TexelFormat));
        #[cfg(feature = "naga-ext")]
        let res = res.or_else(|()| {
            AccelerationStructureTag::from_str(s).map(Enumerant::AccelerationStructureTag)
        });
        res
    }
}

// -----------------------
// CONTEXT-DEPENDENT NAMES
// -----------------------
// reference: <https://www.w3.org/TR/WGSL/#context-dependent-names>

/// Built-in value names.
///
/// Context-dependent tokens.
///
/// Reference: <https://www.w3.org/TR/WGSL/#builtin-value-names>
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BuiltinValue {
    VertexIndex,
    InstanceIndex,
    ClipDistances, // requires WGSL extension clip_distances
    Position,
    FrontFacing,
    FragDepth,
    PrimitiveIndex, // requires WGSL extension primitive_index
    SampleIndex,
    SampleMask,
    LocalInvocationId,
    LocalInvocationIndex,
    GlobalInvocationId,
    GlobalInvocationIndex, // requires WGSL extension linear_indexing
    WorkgroupId,
    WorkgroupIndex, // requires WGSL extension linear_indexing
    NumWorkgroups,
    SubgroupInvocationId, // requires WGSL extension subgroups
    SubgroupSize,         // requires WGSL extension subgroups
    SubgroupId,           // requires WGSL extension subgroups and subgroup_id
    NumSubgroups,         // requires WGSL extension subgroups and subgroup_id

    // naga extensions below. Reference:
    // https://github.com/gfx-rs/wgpu/blob/trunk/naga/src/front/wgsl/parse/conv.rs
    #[cfg(feature = "naga-ext")]
    ViewIndex,
    #[cfg(feature = "naga-ext")]
    DrawIndex,
    #[cfg(feature = "naga-ext")]
    Barycentric,
    #[cfg(feature = "naga-ext")]
    BarycentricNoPerspective,

    // Mesh shaders
    #[cfg(feature = "naga-ext")]
    CullPrimitive,
    #[cfg(feature = "naga-ext")]
    PointIndex,
    #[cfg(feature = "naga-ext")]
    LineIndices,
    #[cfg(feature = "naga-ext")]
    TriangleIndices,
    #[cfg(feature = "naga-ext")]
    MeshTaskSize,
    #[cfg(feature = "naga-ext")]
    VertexCount,
    #[cfg(feature = "naga-ext")]
    Vertices,
    #[cfg(feature = "naga-ext")]
    PrimitiveCount,
    #[cfg(feature = "naga-ext")]
    Primitives,

    // Ray tracing pipelines
    /// `vec3<u32>`, available in all ray tracing stages.
    #[cfg(feature = "naga-ext")]
    RayInvocationId,
    /// `vec3<u32>`, available in all ray tracing stages.
    #[cfg(feature = "naga-ext")]
    NumRayInvocations,
    /// `u32`, available in the `any_hit` and `closest_hit` stages.
    #[cfg(feature = "naga-ext")]
    InstanceCustomData,
    /// `u32`, available in the `any_hit` and `closest_hit` stages.
    #[cfg(feature = "naga-ext")]
    GeometryIndex,
    /// `vec3<f32>`, available in the `any_hit`, `closest_hit` and `miss` stages.
    #[cfg(feature = "naga-ext")]
    WorldRayOrigin,
    /// `vec3<f32>`, available in the `any_hit`, `closest_hit` and `miss` stages.
    #[cfg(feature = "naga-ext")]
    WorldRayDirection,
    /// `vec3<f32>`, available in the `any_hit` and `closest_hit` stages.
    #[cfg(feature = "naga-ext")]
    ObjectRayOrigin,
    /// `vec3<f32>`, available in the `any_hit` and `closest_hit` stages.
    #[cfg(feature = "naga-ext")]
    ObjectRayDirection,
    /// `f32`, available in the `any_hit`, `closest_hit` and `miss` stages.
    #[cfg(feature = "naga-ext")]
    RayTMin,
    /// `f32`, available in the `any_hit`, `closest_hit` and `miss` stages.
    #[cfg(feature = "naga-ext")]
    RayTCurrentMax,
    /// `mat4x3<f32>`, available in the `any_hit` and `closest_hit` stages.
    #[cfg(feature = "naga-ext")]
    ObjectToWorld,
    /// `mat4x3<f32>`, available in the `any_hit` and `closest_hit` stages.
    #[cfg(feature = "naga-ext")]
    WorldToObject,
    /// `u32`, available in the `any_hit` and `closest_hit` stages.
    #[cfg(feature = "naga-ext")]
    HitKind,
    #[cfg(feature = "naga-ext")]
    HitBarycentrics,
}

/// Diagnostic Severity Control Names.
///
/// Context-dependent tokens.
///
/// Reference: <https://www.w3.org/TR/WGSL/#diagnostic-severity-control-names>
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DiagnosticSeverity {
    Error,
    Warning,
    Info,
    Off,
}

///  Interpolation Type Names.
///
/// Context-dependent tokens.
///
/// Reference: <https://www.w3.org/TR/WGSL/#interpolation-type-names>
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InterpolationType {
    Perspective,
    Linear,
    Flat,
}

/// Interpolation Sampling Names.
///
/// Context-dependent tokens.
///
/// Reference: <https://www.w3.org/TR/WGSL/#interpolation-sampling-names>
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InterpolationSampling {
    Center,
    Centroid,
    Sample,
    First,
    Either,
}

/// Naga extension: Conservative Depth.
#[cfg(feature = "naga-ext")]
#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConservativeDepth {
    GreaterEqual,
    LessEqual,
    Unchanged,
}

// -----------------------
// CONTEXT-DEPENDENT NAMES
// -----------------------
// reference: <https://www.w3.org/TR/WGSL/#context-dependent-names>

#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnaryOperator {
    /// `!`
    LogicalNegation,
    /// `-`
    Negation,
    /// `~`
    BitwiseComplement,
    /// `&`
    AddressOf,
    /// `*`
    Indirection,
}

#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryOperator {
    /// `||`
    ShortCircuitOr,
    /// `&&`
    ShortCircuitAnd,
    /// `+`
    Addition,
    /// `-`
    Subtraction,
    /// `*`
    Multiplication,
    /// `/`
    Division,
    /// `%`
    Remainder,
    /// `==`
    Equality,
    /// `!=`
    Inequality,
    /// `<`
    LessThan,
    /// `<=`
    LessThanEqual,
    /// `>`
    GreaterThan,
    /// `>=`
    GreaterThanEqual,
    /// `|`
    /// Note: this is both the "bitwise OR" and "logical OR" operator.
    BitwiseOr,
    /// `&`
    /// Note: this is both the "bitwise AND" and "logical AND" operator.
    BitwiseAnd,
    /// `^`
    BitwiseXor,
    /// `<<`
    ShiftLeft,
    /// `>>`
    ShiftRight,
}

#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AssignmentOperator {
    /// `=`
    Equal,
    /// `+=`
    PlusEqual,
    /// `-=`
    MinusEqual,
    /// `*=`
    TimesEqual,
    /// `/=`
    DivisionEqual,
    /// `%=`
    ModuloEqual,
    /// `&=`
    AndEqual,
    /// `|=`
    OrEqual,
    /// `^=`
    XorEqual,
    /// `>>=`
    ShiftRightAssign,
    /// `<<=`
    ShiftLeftAssign,
}

// ---------------
// Implementations
// ---------------

impl AccessMode {
    /// Is [`Self::Read`] or [`Self::ReadWrite`]
    pub fn is_read(&self) -> bool {
        matches!(self, Self::Read | Self::ReadWrite)
    }
    /// Is [`Self::Write`] or [`Self::ReadWrite`]
    pub fn is_write(&self) -> bool {
        matches!(self, Self::Write | Self::ReadWrite)
    }
}

#[cfg_attr(feature = "tokrepr", derive(TokRepr))]
#[cfg_attr(feature = "serde", derive(Serialize, Deserialize))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SampledType {
    I32,
    U32,
    F32,
    #[cfg(feature = "naga-ext")]
    /// r64uint
    U64,
}

impl TexelFormat {
    pub fn channel_type(&self) -> SampledType {
        match self {
            TexelFormat::Rgba8Unorm => SampledType::F32,
            TexelFormat::Rgba8Snorm => SampledType::F32,
            TexelFormat::Rgba8Uint => SampledType::U32,
            TexelFormat::Rgba8Sint => SampledType::I32,
            TexelFormat::Rgba16Uint => SampledType::U32,
            TexelFormat::Rgba16Sint => SampledType::I32,
            TexelFormat::Rgba16Float => SampledType::F32,
            TexelFormat::R32Uint => SampledType::U32,
            TexelFormat::R32Sint => SampledType::I32,
            TexelFormat::R32Float => SampledType::F32,
            TexelFormat::Rg32Uint => SampledType::U32,
            TexelFormat::Rg32Sint => SampledType::I32,
            TexelFormat::Rg32Float => SampledType::F32,
            TexelFormat::Rgba32Uint => SampledType::U32,
            TexelFormat::Rgba32Sint => SampledType::I32,
            TexelFormat::Rgba32Float => SampledType::F32,
            TexelFormat::Bgra8Unorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Unorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Snorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Uint => SampledType::U32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Sint => SampledType::I32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Unorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Snorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Uint => SampledType::U32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Sint => SampledType::I32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Float => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Unorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Snorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Uint => SampledType::U32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Sint => SampledType::I32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Unorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Snorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Uint => SampledType::U32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Sint => SampledType::I32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Float => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgb10a2Uint => SampledType::U32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgb10a2Unorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg11b10Ufloat => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R64Uint => SampledType::U64,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgba16Unorm => SampledType::F32,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgba16Snorm => SampledType::F32,
        }
    }

    pub fn num_channels(&self) -> u32 {
        match self {
            TexelFormat::Rgba8Unorm => 4,
            TexelFormat::Rgba8Snorm => 4,
            TexelFormat::Rgba8Uint => 4,
            TexelFormat::Rgba8Sint => 4,
            TexelFormat::Rgba16Uint => 4,
            TexelFormat::Rgba16Sint => 4,
            TexelFormat::Rgba16Float => 4,
            TexelFormat::R32Uint => 1,
            TexelFormat::R32Sint => 1,
            TexelFormat::R32Float => 1,
            TexelFormat::Rg32Uint => 2,
            TexelFormat::Rg32Sint => 2,
            TexelFormat::Rg32Float => 2,
            TexelFormat::Rgba32Uint => 4,
            TexelFormat::Rgba32Sint => 4,
            TexelFormat::Rgba32Float => 4,
            TexelFormat::Bgra8Unorm => 4,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Unorm => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Snorm => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Uint => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Sint => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Unorm => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Snorm => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Uint => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Sint => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Float => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Unorm => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Snorm => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Uint => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Sint => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Unorm => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Snorm => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Uint => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Sint => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Float => 2,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgb10a2Uint => 4,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgb10a2Unorm => 4,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg11b10Ufloat => 3,
            #[cfg(feature = "naga-ext")]
            TexelFormat::R64Uint => 1,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgba16Unorm => 4,
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgba16Snorm => 4,
        }
    }
}

// -------------
// FromStr impls
// -------------

impl FromStr for AddressSpace {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "function" => Ok(Self::Function),
            "private" => Ok(Self::Private),
            "workgroup" => Ok(Self::Workgroup),
            "uniform" => Ok(Self::Uniform),
            "storage" => Ok(Self::Storage),
            "immediate" => Ok(Self::Immediate),
            #[cfg(feature = "naga-ext")]
            "task_payload" => Ok(Self::TaskPayload),
            #[cfg(feature = "naga-ext")]
            "ray_payload" => Ok(Self::RayPayload),
            #[cfg(feature = "naga-ext")]
            "incoming_ray_payload" => Ok(Self::IncomingRayPayload),
            // "WGSL predeclares an enumerant for each address space, except for the handle address space."
            // "handle" => Ok(Self::Handle),
            _ => Err(()),
        }
    }
}

impl FromStr for AccessMode {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "read" => Ok(Self::Read),
            "write" => Ok(Self::Write),
            "read_write" => Ok(Self::ReadWrite),
            #[cfg(feature = "naga-ext")]
            "atomic" => Ok(Self::Atomic),
            _ => Err(()),
        }
    }
}

impl FromStr for TexelFormat {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "rgba8unorm" => Ok(Self::Rgba8Unorm),
            "rgba8snorm" => Ok(Self::Rgba8Snorm),
            "rgba8uint" => Ok(Self::Rgba8Uint),
            "rgba8sint" => Ok(Self::Rgba8Sint),
            "rgba16uint" => Ok(Self::Rgba16Uint),
            "rgba16sint" => Ok(Self::Rgba16Sint),
            "rgba16float" => Ok(Self::Rgba16Float),
            "r32uint" => Ok(Self::R32Uint),
            "r32sint" => Ok(Self::R32Sint),
            "r32float" => Ok(Self::R32Float),
            "rg32uint" => Ok(Self::Rg32Uint),
            "rg32sint" => Ok(Self::Rg32Sint),
            "rg32float" => Ok(Self::Rg32Float),
            "rgba32uint" => Ok(Self::Rgba32Uint),
            "rgba32sint" => Ok(Self::Rgba32Sint),
            "rgba32float" => Ok(Self::Rgba32Float),
            "bgra8unorm" => Ok(Self::Bgra8Unorm),
            #[cfg(feature = "naga-ext")]
            "r8unorm" => Ok(Self::R8Unorm),
            #[cfg(feature = "naga-ext")]
            "r8snorm" => Ok(Self::R8Snorm),
            #[cfg(feature = "naga-ext")]
            "r8uint" => Ok(Self::R8Uint),
            #[cfg(feature = "naga-ext")]
            "r8sint" => Ok(Self::R8Sint),
            #[cfg(feature = "naga-ext")]
            "r16unorm" => Ok(Self::R16Unorm),
            #[cfg(feature = "naga-ext")]
            "r16snorm" => Ok(Self::R16Snorm),
            #[cfg(feature = "naga-ext")]
            "r16uint" => Ok(Self::R16Uint),
            #[cfg(feature = "naga-ext")]
            "r16sint" => Ok(Self::R16Sint),
            #[cfg(feature = "naga-ext")]
            "r16float" => Ok(Self::R16Float),
            #[cfg(feature = "naga-ext")]
            "rg8unorm" => Ok(Self::Rg8Unorm),
            #[cfg(feature = "naga-ext")]
            "rg8snorm" => Ok(Self::Rg8Snorm),
            #[cfg(feature = "naga-ext")]
            "rg8uint" => Ok(Self::Rg8Uint),
            #[cfg(feature = "naga-ext")]
            "rg8sint" => Ok(Self::Rg8Sint),
            #[cfg(feature = "naga-ext")]
            "rg16unorm" => Ok(Self::Rg16Unorm),
            #[cfg(feature = "naga-ext")]
            "rg16snorm" => Ok(Self::Rg16Snorm),
            #[cfg(feature = "naga-ext")]
            "rg16uint" => Ok(Self::Rg16Uint),
            #[cfg(feature = "naga-ext")]
            "rg16sint" => Ok(Self::Rg16Sint),
            #[cfg(feature = "naga-ext")]
            "rg16float" => Ok(Self::Rg16Float),
            #[cfg(feature = "naga-ext")]
            "rgb10a2uint" => Ok(Self::Rgb10a2Uint),
            #[cfg(feature = "naga-ext")]
            "rgb10a2unorm" => Ok(Self::Rgb10a2Unorm),
            #[cfg(feature = "naga-ext")]
            "rg11b10ufloat" => Ok(Self::Rg11b10Ufloat),
            #[cfg(feature = "naga-ext")]
            "r64uint" => Ok(Self::R64Uint),
            #[cfg(feature = "naga-ext")]
            "rgba16unorm" => Ok(Self::Rgba16Unorm),
            #[cfg(feature = "naga-ext")]
            "rgba16snorm" => Ok(Self::Rgba16Snorm),
            _ => Err(()),
        }
    }
}

#[cfg(feature = "naga-ext")]
impl FromStr for AccelerationStructureTag {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "vertex_return" => Ok(Self::VertexReturn),
            _ => Err(()),
        }
    }
}

impl FromStr for DiagnosticSeverity {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "error" => Ok(Self::Error),
            "warning" => Ok(Self::Warning),
            "info" => Ok(Self::Info),
            "off" => Ok(Self::Off),
            _ => Err(()),
        }
    }
}

impl FromStr for BuiltinValue {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "vertex_index" => Ok(Self::VertexIndex),
            "instance_index" => Ok(Self::InstanceIndex),
            "clip_distances" => Ok(Self::ClipDistances),
            "position" => Ok(Self::Position),
            "front_facing" => Ok(Self::FrontFacing),
            "frag_depth" => Ok(Self::FragDepth),
            "primitive_index" => Ok(Self::PrimitiveIndex),
            "sample_index" => Ok(Self::SampleIndex),
            "sample_mask" => Ok(Self::SampleMask),
            "local_invocation_id" => Ok(Self::LocalInvocationId),
            "local_invocation_index" => Ok(Self::LocalInvocationIndex),
            "global_invocation_id" => Ok(Self::GlobalInvocationId),
            "global_invocation_index" => Ok(Self::GlobalInvocationIndex),
            "workgroup_id" => Ok(Self::WorkgroupId),
            "workgroup_index" => Ok(Self::WorkgroupIndex),
            "num_workgroups" => Ok(Self::NumWorkgroups),
            "subgroup_invocation_id" => Ok(Self::SubgroupInvocationId),
            "subgroup_size" => Ok(Self::SubgroupSize),
            "subgroup_id" => Ok(Self::SubgroupId),
            "num_subgroups" => Ok(Self::NumSubgroups),

            #[cfg(feature = "naga-ext")]
            "view_index" => Ok(Self::ViewIndex),
            #[cfg(feature = "naga-ext")]
            "draw_index" => Ok(Self::DrawIndex),
            #[cfg(feature = "naga-ext")]
            "barycentric" => Ok(Self::Barycentric),
            #[cfg(feature = "naga-ext")]
            "barycentric_no_perspective" => Ok(Self::BarycentricNoPerspective),

            #[cfg(feature = "naga-ext")]
            "cull_primitive" => Ok(Self::CullPrimitive),
            #[cfg(feature = "naga-ext")]
            "point_index" => Ok(Self::PointIndex),
            #[cfg(feature = "naga-ext")]
            "line_indices" => Ok(Self::LineIndices),
            #[cfg(feature = "naga-ext")]
            "triangle_indices" => Ok(Self::TriangleIndices),
            #[cfg(feature = "naga-ext")]
            "mesh_task_size" => Ok(Self::MeshTaskSize),
            #[cfg(feature = "naga-ext")]
            "vertex_count" => Ok(Self::VertexCount),
            #[cfg(feature = "naga-ext")]
            "vertices" => Ok(Self::Vertices),
            #[cfg(feature = "naga-ext")]
            "primitive_count" => Ok(Self::PrimitiveCount),
            #[cfg(feature = "naga-ext")]
            "primitives" => Ok(Self::Primitives),

            #[cfg(feature = "naga-ext")]
            "ray_invocation_id" => Ok(Self::RayInvocationId),
            #[cfg(feature = "naga-ext")]
            "num_ray_invocations" => Ok(Self::NumRayInvocations),
            #[cfg(feature = "naga-ext")]
            "instance_custom_data" => Ok(Self::InstanceCustomData),
            #[cfg(feature = "naga-ext")]
            "geometry_index" => Ok(Self::GeometryIndex),
            #[cfg(feature = "naga-ext")]
            "world_ray_origin" => Ok(Self::WorldRayOrigin),
            #[cfg(feature = "naga-ext")]
            "world_ray_direction" => Ok(Self::WorldRayDirection),
            #[cfg(feature = "naga-ext")]
            "object_ray_origin" => Ok(Self::ObjectRayOrigin),
            #[cfg(feature = "naga-ext")]
            "object_ray_direction" => Ok(Self::ObjectRayDirection),
            #[cfg(feature = "naga-ext")]
            "ray_t_min" => Ok(Self::RayTMin),
            #[cfg(feature = "naga-ext")]
            "ray_t_current_max" => Ok(Self::RayTCurrentMax),
            #[cfg(feature = "naga-ext")]
            "object_to_world" => Ok(Self::ObjectToWorld),
            #[cfg(feature = "naga-ext")]
            "world_to_object" => Ok(Self::WorldToObject),
            #[cfg(feature = "naga-ext")]
            "hit_kind" => Ok(Self::HitKind),
            #[cfg(feature = "naga-ext")]
            "hit_barycentrics" => Ok(Self::HitBarycentrics),

            _ => Err(()),
        }
    }
}

impl FromStr for InterpolationType {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "perspective" => Ok(Self::Perspective),
            "linear" => Ok(Self::Linear),
            "flat" => Ok(Self::Flat),
            _ => Err(()),
        }
    }
}

impl FromStr for InterpolationSampling {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "center" => Ok(Self::Center),
            "centroid" => Ok(Self::Centroid),
            "sample" => Ok(Self::Sample),
            "first" => Ok(Self::First),
            "either" => Ok(Self::Either),
            _ => Err(()),
        }
    }
}

#[cfg(feature = "naga-ext")]
impl FromStr for ConservativeDepth {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "greater_equal" => Ok(Self::GreaterEqual),
            "less_equal" => Ok(Self::LessEqual),
            "unchanged" => Ok(Self::Unchanged),
            _ => Err(()),
        }
    }
}

impl FromStr for SampledType {
    type Err = ();

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "i32" => Ok(Self::I32),
            "u32" => Ok(Self::U32),
            "f32" => Ok(Self::F32),
            _ => Err(()),
        }
    }
}

// -------------
// Display impls
// -------------

impl Display for AddressSpace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Function => write!(f, "function"),
            Self::Private => write!(f, "private"),
            Self::Workgroup => write!(f, "workgroup"),
            Self::Uniform => write!(f, "uniform"),
            Self::Storage => write!(f, "storage"),
            Self::Handle => write!(f, "handle"),
            Self::Immediate => write!(f, "immediate"),
            #[cfg(feature = "naga-ext")]
            Self::TaskPayload => write!(f, "task_payload"),
            #[cfg(feature = "naga-ext")]
            Self::RayPayload => write!(f, "ray_payload"),
            #[cfg(feature = "naga-ext")]
            Self::IncomingRayPayload => write!(f, "incoming_ray_payload"),
        }
    }
}

impl Display for AccessMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Read => write!(f, "read"),
            Self::Write => write!(f, "write"),
            Self::ReadWrite => write!(f, "read_write"),
            #[cfg(feature = "naga-ext")]
            Self::Atomic => write!(f, "atomic"),
        }
    }
}

impl Display for TexelFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TexelFormat::Rgba8Unorm => write!(f, "rgba8unorm"),
            TexelFormat::Rgba8Snorm => write!(f, "rgba8snorm"),
            TexelFormat::Rgba8Uint => write!(f, "rgba8uint"),
            TexelFormat::Rgba8Sint => write!(f, "rgba8sint"),
            TexelFormat::Rgba16Uint => write!(f, "rgba16uint"),
            TexelFormat::Rgba16Sint => write!(f, "rgba16sint"),
            TexelFormat::Rgba16Float => write!(f, "rgba16float"),
            TexelFormat::R32Uint => write!(f, "r32uint"),
            TexelFormat::R32Sint => write!(f, "r32sint"),
            TexelFormat::R32Float => write!(f, "r32float"),
            TexelFormat::Rg32Uint => write!(f, "rg32uint"),
            TexelFormat::Rg32Sint => write!(f, "rg32sint"),
            TexelFormat::Rg32Float => write!(f, "rg32float"),
            TexelFormat::Rgba32Uint => write!(f, "rgba32uint"),
            TexelFormat::Rgba32Sint => write!(f, "rgba32sint"),
            TexelFormat::Rgba32Float => write!(f, "rgba32float"),
            TexelFormat::Bgra8Unorm => write!(f, "bgra8unorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Unorm => write!(f, "r8unorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Snorm => write!(f, "r8snorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Uint => write!(f, "r8uint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R8Sint => write!(f, "r8sint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Unorm => write!(f, "r16unorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Snorm => write!(f, "r16snorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Uint => write!(f, "r16uint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Sint => write!(f, "r16sint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R16Float => write!(f, "r16float"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Unorm => write!(f, "rg8unorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Snorm => write!(f, "rg8snorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Uint => write!(f, "rg8uint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg8Sint => write!(f, "rg8sint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Unorm => write!(f, "rg16unorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Snorm => write!(f, "rg16snorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Uint => write!(f, "rg16uint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Sint => write!(f, "rg16sint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg16Float => write!(f, "rg16float"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgb10a2Uint => write!(f, "rgb10a2uint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgb10a2Unorm => write!(f, "rgb10a2unorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rg11b10Ufloat => write!(f, "rg11b10ufloat"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::R64Uint => write!(f, "r64uint"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgba16Unorm => write!(f, "rgba16unorm"),
            #[cfg(feature = "naga-ext")]
            TexelFormat::Rgba16Snorm => write!(f, "rgba16snorm"),
        }
    }
}

#[cfg(feature = "naga-ext")]
impl Display for AccelerationStructureTag {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::VertexReturn => write!(f, "vertex_return"),
        }
    }
}

impl Display for BuiltinValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::VertexIndex => write!(f, "vertex_index"),
            Self::InstanceIndex => write!(f, "instance_index"),
            Self::ClipDistances => write!(f, "clip_distances"),
            Self::Position => write!(f, "position"),
            Self::FrontFacing => write!(f, "front_facing"),
            Self::FragDepth => write!(f, "frag_depth"),
            Self::PrimitiveIndex => write!(f, "primitive_index"),
            Self::SampleIndex => write!(f, "sample_index"),
            Self::SampleMask => write!(f, "sample_mask"),
            Self::LocalInvocationId => write!(f, "local_invocation_id"),
            Self::LocalInvocationIndex => write!(f, "local_invocation_index"),
            Self::GlobalInvocationId => write!(f, "global_invocation_id"),
            Self::GlobalInvocationIndex => write!(f, "global_invocation_index"),
            Self::WorkgroupId => write!(f, "workgroup_id"),
            Self::WorkgroupIndex => write!(f, "workgroup_index"),
            Self::NumWorkgroups => write!(f, "num_workgroups"),
            Self::SubgroupInvocationId => write!(f, "subgroup_invocation_id"),
            Self::SubgroupSize => write!(f, "subgroup_size"),
            Self::SubgroupId => write!(f, "subgroup_id"),
            Self::NumSubgroups => write!(f, "num_subgroups"),

            #[cfg(feature = "naga-ext")]
            Self::ViewIndex => write!(f, "view_index"),
            #[cfg(feature = "naga-ext")]
            Self::DrawIndex => write!(f, "draw_index"),
            #[cfg(feature = "naga-ext")]
            Self::Barycentric => write!(f, "barycentric"),
            #[cfg(feature = "naga-ext")]
            Self::BarycentricNoPerspective => write!(f, "barycentric_no_perspective"),

            #[cfg(feature = "naga-ext")]
            Self::CullPrimitive => write!(f, "cull_primitive"),
            #[cfg(feature = "naga-ext")]
            Self::PointIndex => write!(f, "point_index"),
            #[cfg(feature = "naga-ext")]
            Self::LineIndices => write!(f, "line_indices"),
            #[cfg(feature = "naga-ext")]
            Self::TriangleIndices => write!(f, "triangle_indices"),
            #[cfg(feature = "naga-ext")]
            Self::MeshTaskSize => write!(f, "mesh_task_size"),
            #[cfg(feature = "naga-ext")]
            Self::VertexCount => write!(f, "vertex_count"),
            #[cfg(feature = "naga-ext")]
            Self::Vertices => write!(f, "vertices"),
            #[cfg(feature = "naga-ext")]
            Self::PrimitiveCount => write!(f, "primitive_count"),
            #[cfg(feature = "naga-ext")]
            Self::Primitives => write!(f, "primitives"),

            #[cfg(feature = "naga-ext")]
            Self::RayInvocationId => write!(f, "ray_invocation_id"),
            #[cfg(feature = "naga-ext")]
            Self::NumRayInvocations => write!(f, "num_ray_invocations"),
            #[cfg(feature = "naga-ext")]
            Self::InstanceCustomData => write!(f, "instance_custom_data"),
            #[cfg(feature = "naga-ext")]
            Self::GeometryIndex => write!(f, "geometry_index"),
            #[cfg(feature = "naga-ext")]
            Self::WorldRayOrigin => write!(f, "world_ray_origin"),
            #[cfg(feature = "naga-ext")]
            Self::WorldRayDirection => write!(f, "world_ray_direction"),
            #[cfg(feature = "naga-ext")]
            Self::ObjectRayOrigin => write!(f, "object_ray_origin"),
            #[cfg(feature = "naga-ext")]
            Self::ObjectRayDirection => write!(f, "object_ray_direction"),
            #[cfg(feature = "naga-ext")]
            Self::RayTMin => write!(f, "ray_t_min"),
            #[cfg(feature = "naga-ext")]
            Self::RayTCurrentMax => write!(f, "ray_t_current_max"),
            #[cfg(feature = "naga-ext")]
            Self::ObjectToWorld => write!(f, "object_to_world"),
            #[cfg(feature = "naga-ext")]
            Self::WorldToObject => write!(f, "world_to_object"),
            #[cfg(feature = "naga-ext")]
            Self::HitKind => write!(f, "hit_kind"),
            #[cfg(feature = "naga-ext")]
            Self::HitBarycentrics => write!(f, "hit_barycentrics"),
        }
    }
}

impl Display for InterpolationType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            InterpolationType::Perspective => write!(f, "perspective"),
            InterpolationType::Linear => write!(f, "linear"),
            InterpolationType::Flat => write!(f, "flat"),
        }
    }
}

impl Display for InterpolationSampling {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Center => write!(f, "center"),
            Self::Centroid => write!(f, "centroid"),
            Self::Sample => write!(f, "sample"),
            Self::First => write!(f, "first"),
            Self::Either => write!(f, "either"),
        }
    }
}

impl Display for UnaryOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            UnaryOperator::LogicalNegation => write!(f, "!"),
            UnaryOperator::Negation => write!(f, "-"),
            UnaryOperator::BitwiseComplement => write!(f, "~"),
            UnaryOperator::AddressOf => write!(f, "&"),
            UnaryOperator::Indirection => write!(f, "*"),
        }
    }
}

impl Display for BinaryOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BinaryOperator::ShortCircuitOr => write!(f, "||"),
            BinaryOperator::ShortCircuitAnd => write!(f, "&&"),
            BinaryOperator::Addition => write!(f, "+"),
            BinaryOperator::Subtraction => write!(f, "-"),
            BinaryOperator::Multiplication => write!(f, "*"),
            BinaryOperator::Division => write!(f, "/"),
            BinaryOperator::Remainder => write!(f, "%"),
            BinaryOperator::Equality => write!(f, "=="),
            BinaryOperator::Inequality => write!(f, "!="),
            BinaryOperator::LessThan => write!(f, "<"),
            BinaryOperator::LessThanEqual => write!(f, "<="),
            BinaryOperator::GreaterThan => write!(f, ">"),
            BinaryOperator::GreaterThanEqual => write!(f, ">="),
            BinaryOperator::BitwiseOr => write!(f, "|"),
            BinaryOperator::BitwiseAnd => write!(f, "&"),
            BinaryOperator::BitwiseXor => write!(f, "^"),
            BinaryOperator::ShiftLeft => write!(f, "<<"),
            BinaryOperator::ShiftRight => write!(f, ">>"),
        }
    }
}

impl Display for AssignmentOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AssignmentOperator::Equal => write!(f, "="),
            AssignmentOperator::PlusEqual => write!(f, "+="),
            AssignmentOperator::MinusEqual => write!(f, "-="),
            AssignmentOperator::TimesEqual => write!(f, "*="),
            AssignmentOperator::DivisionEqual => write!(f, "/="),
            AssignmentOperator::ModuloEqual => write!(f, "%="),
            AssignmentOperator::AndEqual => write!(f, "&="),
            AssignmentOperator::OrEqual => write!(f, "|="),
            AssignmentOperator::XorEqual => write!(f, "^="),
            AssignmentOperator::ShiftRightAssign => write!(f, ">>="),
            AssignmentOperator::ShiftLeftAssign => write!(f, "<<="),
        }
    }
}

#[cfg(feature = "naga-ext")]
impl Display for ConservativeDepth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::GreaterEqual => write!(f, "greater_equal"),
            Self::LessEqual => write!(f, "less_equal"),
            Self::Unchanged => write!(f, "unchanged"),
        }
    }
}

impl Display for DiagnosticSeverity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Error => write!(f, "error"),
            Self::Warning => write!(f, "warning"),
            Self::Info => write!(f, "info"),
            Self::Off => write!(f, "off"),
        }
    }
}

impl Display for SampledType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SampledType::I32 => write!(f, "i32"),
            SampledType::U32 => write!(f, "u32"),
            SampledType::F32 => write!(f, "f32"),
            #[cfg(feature = "naga-ext")]
            SampledType::U64 => write!(f, "u64"),
        }
    }
}
