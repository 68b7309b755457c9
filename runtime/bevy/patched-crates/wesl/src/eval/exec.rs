use std::{collections::HashMap, fmt::Display, iter::zip};
use wgsl_types::{
    ShaderStage,
    builtin::{call_builtin_fn, is_ctor, struct_ctor},
    conv::Convert,
    inst::{Instance, LiteralInstance, RefInstance},
    syntax::{AccessMode, AddressSpace},
    tplt::TpltParam,
    ty::{Ty, Type},
};

use crate::eval::PRELUDE;

use super::{
    ATTR_INTRINSIC, Context, Eval, EvalError, EvalTy, ScopeKind, SyntaxUtil, attrs::EvalAttrs,
    eval_tplt_arg, ty_eval_ty,
};

use wgsl_parse::{SyntaxNode, span::Spanned, syntax::*};

type E = EvalError;

// reference: https://www.w3.org/TR/WGSL/#behaviors
#[derive(Clone, Debug, PartialEq)]
pub enum Flow {
    Next,
    Break,
    Continue,
    Return(Option<Instance>),
}

impl From<Instance> for Flow {
    fn from(inst: Instance) -> Self {
        Self::Return(Some(inst))
    }
}

macro_rules! with_stage {
    ($ctx:expr, $stage:expr, $body:tt) => {{
        let stage = $ctx.stage;
        $ctx.stage = $stage;
        #[allow(clippy::redundant_closure_call)]
        let body = (|| $body)();
        $ctx.stage = stage;
        body
    }};
}

// because some places in the grammar requires that no scope is created when executing a
// CompoundStatement, such as for loops with initializer or function invocations.
//
// * 'Regular': compute statements in a regular scope, can shadow parent scope.
// * 'Transparent': parent scope declarations cannot be shadowed.
// * 'Leaking': local declarations are leaked into the parent scope.
#[derive(Clone, Copy)]
pub(crate) enum CompoundScope {
    Regular,
    Transparent,
    Leaking,
}

impl CompoundScope {
    pub(crate) fn push(&self, ctx: &mut Context) {
        match self {
            CompoundScope::Regular => {
                ctx.scope.push();
            }
            CompoundScope::Transparent => {
                ctx.scope.push_transparent();
            }
            CompoundScope::Leaking => {}
        }
    }

    pub(crate) fn pop(&self, ctx: &mut Context) {
        match self {
            CompoundScope::Regular | CompoundScope::Transparent => {
                ctx.scope.pop();
            }
            CompoundScope::Leaking => {}
        }
    }
}

macro_rules! with_scope {
    ($ctx:expr, $body:tt) => {{ with_scope!($ctx, CompoundScope::Regular, $body) }};
    ($ctx:expr, $scoping:expr, $body:tt) => {{
        $scoping.push($ctx);
        #[allow(clippy::redundant_closure_call)]
        let body = (|| $body)();
        $scoping.pop($ctx);
        body
    }};
}

macro_rules! module_scope {
    ($ctx:expr, $body:tt) => {{
        assert!($ctx.scope.is_root());
        let kind = $ctx.kind;
        $ctx.kind = ScopeKind::Module;
        #[allow(clippy::redundant_closure_call)]
        let body = (|| $body)();
        $ctx.kind = kind;
        body
    }};
}

macro_rules! function_scope {
    ($ctx:expr, $body:tt) => {{
        assert!(!$ctx.scope.is_root());
        let kind = $ctx.kind;
        $ctx.kind = ScopeKind::Function;
        #[allow(clippy::redundant_closure_call)]
        let body = (|| $body)();
        $ctx.kind = kind;
        body
    }};
}

pub(super) use with_scope;
pub(super) use with_stage;

impl Display for Flow {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Flow::Next => write!(f, "void"),
            Flow::Break => write!(f, "break"),
            Flow::Continue => write!(f, "continue"),
            Flow::Return(_) => write!(f, "return"),
        }
    }
}

pub trait Exec {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E>;
}

impl<T: Exec> Exec for Spanned<T> {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        self.node().exec(ctx).inspect_err(|_| {
            ctx.set_err_span_ctx(self.span());
        })
    }
}

impl Exec for TranslationUnit {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        module_scope!(ctx, {
            for decl in PRELUDE
                .global_declarations
                .iter()
                .chain(&ctx.source.global_declarations)
            {
                let flow = decl.exec(ctx)?;
                match flow {
                    Flow::Next => (),
                    Flow::Break | Flow::Continue | Flow::Return(_) => {
                        if let Some(ident) = decl.ident() {
                            ctx.set_err_decl_ctx(ident.to_string());
                        }
                        return Err(E::FlowInModule(flow));
                    }
                }
            }

            Ok(Flow::Next)
        })
    }
}

impl Exec for GlobalDeclaration {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        match self {
            GlobalDeclaration::Declaration(decl) => {
                if ctx.scope.contains(&decl.ident.name()) {
                    // because of module-scope hoisting, declarations may be executed out-of-order.
                    // TODO: check no duplicate declarations?
                    Ok(Flow::Next)
                } else {
                    decl.exec(ctx)
                }
            }
            GlobalDeclaration::ConstAssert(decl) => decl.exec(ctx),
            _ => Ok(Flow::Next),
        }
        .inspect_err(|_| {
            if let Some(ident) = self.ident() {
                ctx.set_err_decl_ctx(ident.to_string());
            }
        })
    }
}

impl Exec for Statement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        match self {
            Statement::Void => Ok(Flow::Next),
            Statement::Compound(s) => s.exec(ctx),
            Statement::Assignment(s) => s.exec(ctx),
            Statement::Increment(s) => s.exec(ctx),
            Statement::Decrement(s) => s.exec(ctx),
            Statement::If(s) => s.exec(ctx),
            Statement::Switch(s) => s.exec(ctx),
            Statement::Loop(s) => s.exec(ctx),
            Statement::For(s) => s.exec(ctx),
            Statement::While(s) => s.exec(ctx),
            Statement::Break(s) => s.exec(ctx),
            Statement::Continue(s) => s.exec(ctx),
            Statement::Return(s) => s.exec(ctx),
            Statement::Discard(s) => s.exec(ctx),
            Statement::FunctionCall(s) => s.exec(ctx),
            Statement::ConstAssert(s) => s.exec(ctx),
            Statement::Declaration(s) => s.exec(ctx),
        }
    }
}

impl Exec for CompoundStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        compound_exec(self, ctx, CompoundScope::Regular)
    }
}

pub(crate) fn compound_exec(
    stmt: &CompoundStatement,
    ctx: &mut Context,
    scoping: CompoundScope,
) -> Result<Flow, E> {
    with_scope!(ctx, scoping, {
        for stmt in &stmt.statements {
            let flow = stmt.exec(ctx)?;
            match flow {
                Flow::Next => (),
                Flow::Break | Flow::Continue | Flow::Return(_) => {
                    return Ok(flow);
                }
            }
        }
        Ok(Flow::Next)
    })
}

impl Exec for AssignmentStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        let is_phony = matches!(self.lhs.node(), Expression::TypeOrIdentifier(TypeExpression { path: None, ident, template_args: None }) if *ident.name() == "_");
        if self.operator == AssignmentOperator::Equal && is_phony {
            let _ = self.rhs.eval(ctx)?;
            return Ok(Flow::Next);
        }

        let lhs = self.lhs.eval(ctx)?;

        if let Instance::Ref(r) = lhs {
            let rhs = self.rhs.eval_value(ctx)?;
            match self.operator {
                AssignmentOperator::Equal => {
                    let rhs = rhs
                        .convert_to(&r.ty)
                        .ok_or_else(|| E::AssignType(rhs.ty(), r.ty.clone()))?;
                    r.write(rhs)?;
                }
                AssignmentOperator::PlusEqual => {
                    let val = r.read()?.op_add(&rhs, ctx.stage)?;
                    r.write(val)?;
                }
                AssignmentOperator::MinusEqual => {
                    let val = r.read()?.op_sub(&rhs, ctx.stage)?;
                    r.write(val)?;
                }
                AssignmentOperator::TimesEqual => {
                    let val = r.read()?.op_mul(&rhs, ctx.stage)?;
                    r.write(val)?;
                }
                AssignmentOperator::DivisionEqual => {
                    let val = r.read()?.op_div(&rhs, ctx.stage)?;
                    r.write(val)?;
                }
                AssignmentOperator::ModuloEqual => {
                    let val = r.read()?.op_rem(&rhs, ctx.stage)?;
                    r.write(val)?;
                }
                AssignmentOperator::AndEqual => {
                    let val = r.read()?.op_bitand(&rhs)?;
                    r.write(val)?;
                }
                AssignmentOperator::OrEqual => {
                    let val = r.read()?.op_bitor(&rhs)?;
                    r.write(val)?;
                }
                AssignmentOperator::XorEqual => {
                    let val = r.read()?.op_bitxor(&rhs)?;
                    r.write(val)?;
                }
                AssignmentOperator::ShiftRightAssign => {
                    let val = r.read()?.op_shr(&rhs, ctx.stage)?;
                    r.write(val)?;
                }
                AssignmentOperator::ShiftLeftAssign => {
                    let val = r.read()?.op_shl(&rhs, ctx.stage)?;
                    r.write(val)?;
                }
            }
            Ok(Flow::Next)
        } else {
            Err(E::NotRef(lhs))
        }
    }
}

impl Exec for IncrementStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        let expr = self.expression.eval(ctx)?;
        if let Instance::Ref(r) = expr {
            let mut r = r.read_write()?;
            match &*r {
                Instance::Literal(LiteralInstance::I32(n)) => {
                    let val = n.checked_add(1).ok_or(E::IncrOverflow)?;
                    let _ = r.write(LiteralInstance::I32(val).into());
                    Ok(Flow::Next)
                }
                Instance::Literal(LiteralInstance::U32(n)) => {
                    let val = n.checked_add(1).ok_or(E::IncrOverflow)?;
                    let _ = r.write(LiteralInstance::U32(val).into());
                    Ok(Flow::Next)
                }
                i => Err(E::IncrType(i.ty())),
            }
        } else {
            Err(E::NotRef(expr))
        }
    }
}

impl Exec for DecrementStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        let expr = self.expression.eval(ctx)?;
        if let Instance::Ref(r) = expr {
            let mut r = r.read_write()?;
            match &*r {
                Instance::Literal(LiteralInstance::I32(n)) => {
                    let val = n.checked_sub(1).ok_or(E::DecrOverflow)?;
                    let _ = r.write(LiteralInstance::I32(val).into());
                    Ok(Flow::Next)
                }
                Instance::Literal(LiteralInstance::U32(n)) => {
                    let val = n.checked_sub(1).ok_or(E::DecrOverflow)?;
                    let _ = r.write(LiteralInstance::U32(val).into());
                    Ok(Flow::Next)
                }
                r => Err(E::DecrType(r.ty())),
            }
        } else {
            Err(E::NotRef(expr))
        }
    }
}

impl Exec for IfStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        {
            let expr = self.if_clause.expression.eval_value(ctx)?;
            let cond = match expr {
                Instance::Literal(LiteralInstance::Bool(b)) => Ok(b),
                _ => Err(E::Type(Type::Bool, expr.ty())),
            }?;

            if cond {
                let flow = self.if_clause.body.exec(ctx)?;
                return Ok(flow);
            }
        }

        for elif in &self.else_if_clauses {
            let expr = elif.expression.eval_value(ctx)?;
            let cond = match expr {
                Instance::Literal(LiteralInstance::Bool(b)) => Ok(b),
                _ => Err(E::Type(Type::Bool, expr.ty())),
            }?;
            if cond {
                let flow = elif.body.exec(ctx)?;
                return Ok(flow);
            }
        }

        if let Some(el) = &self.else_clause {
            let flow = el.body.exec(ctx)?;
            return Ok(flow);
        }

        Ok(Flow::Next)
    }
}

impl Exec for SwitchStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        let expr = self.expression.eval_value(ctx)?;
        let ty = expr.ty();

        for clause in &self.clauses {
            for selector in &clause.case_selectors {
                match selector {
                    CaseSelector::Default => {
                        let flow = clause.body.exec(ctx)?;
                        if flow == Flow::Break {
                            return Ok(Flow::Next);
                        } else {
                            return Ok(flow);
                        }
                    }
                    CaseSelector::Expression(e) => {
                        let e = with_stage!(ctx, ShaderStage::Const, { e.eval_value(ctx) })?;
                        let e = e
                            .convert_to(&ty)
                            .ok_or_else(|| E::Conversion(e.ty(), ty.clone()))?;
                        if e == expr {
                            let flow = clause.body.exec(ctx)?;
                            if flow == Flow::Break {
                                return Ok(Flow::Next);
                            } else {
                                return Ok(flow);
                            }
                        }
                    }
                }
            }
        }

        Ok(Flow::Next)
    }
}

impl Exec for LoopStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        loop {
            let flow = with_scope!(ctx, {
                // we track scope manually because the continuing statement is actually
                // part of the body block.
                let flow = compound_exec(&self.body, ctx, CompoundScope::Leaking)?;
                match flow {
                    Flow::Next | Flow::Continue => {
                        if let Some(cont) = &self.continuing {
                            cont.exec(ctx) // may be Flow::Next or Flow::Break (for break-if)
                        } else {
                            Ok(Flow::Next)
                        }
                    }
                    Flow::Break | Flow::Return(_) => Ok(flow),
                }
            })?;

            // we end the loop if there was a return, break or break-if.
            match flow {
                Flow::Next | Flow::Continue => (),
                Flow::Break => return Ok(Flow::Next),
                Flow::Return(_) => return Ok(flow),
            }
        }
    }
}

impl Exec for ContinuingStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        with_scope!(ctx, {
            // we track scope manually because the break-if statement is actually
            // part of the body block.
            let flow = compound_exec(&self.body, ctx, CompoundScope::Leaking)?;
            match flow {
                Flow::Next => {
                    if let Some(break_if) = &self.break_if {
                        let expr = break_if.expression.eval_value(ctx)?;
                        let cond = match expr {
                            Instance::Literal(LiteralInstance::Bool(b)) => Ok(b),
                            _ => Err(E::Type(Type::Bool, expr.ty())),
                        }?;
                        if cond {
                            Ok(Flow::Break)
                        } else {
                            Ok(Flow::Next)
                        }
                    } else {
                        Ok(Flow::Next)
                    }
                }
                Flow::Break | Flow::Continue | Flow::Return(_) => Err(E::FlowInContinuing(flow)),
            }
        })
    }
}

impl Exec for ForStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        // the initializer is in the same scope as the body.
        // https://github.com/gpuweb/gpuweb/issues/5024
        with_scope!(ctx, {
            if let Some(init) = &self.initializer {
                let flow = init.exec(ctx)?;
                if flow != Flow::Next {
                    return Ok(flow);
                }
            }

            loop {
                let cond = self
                    .condition
                    .as_ref()
                    .map(|expr| {
                        let expr = expr.eval_value(ctx)?;
                        match expr {
                            Instance::Literal(LiteralInstance::Bool(b)) => Ok(b),
                            _ => Err(E::Type(Type::Bool, expr.ty())),
                        }
                    })
                    .unwrap_or(Ok(false))?;

                if !cond {
                    break;
                }

                // the body has to run in the same scope as the initializer.
                let flow = compound_exec(&self.body, ctx, CompoundScope::Transparent)?;

                match flow {
                    Flow::Next | Flow::Continue => {
                        if let Some(updt) = &self.update {
                            updt.exec(ctx)?;
                        }
                    }
                    Flow::Break => {
                        break;
                    }
                    Flow::Return(_) => {
                        return Ok(flow);
                    }
                }
            }

            Ok(Flow::Next)
        })
    }
}

impl Exec for WhileStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        loop {
            let expr = self.condition.eval_value(ctx)?;
            let cond = match expr {
                Instance::Literal(LiteralInstance::Bool(b)) => Ok(b),
                _ => Err(E::Type(Type::Bool, expr.ty())),
            }?;

            if cond {
                let flow = self.body.exec(ctx)?;
                match flow {
                    Flow::Next | Flow::Continue => (),
                    Flow::Break => return Ok(Flow::Next),
                    Flow::Return(_) => return Ok(flow),
                }
            } else {
                return Ok(Flow::Next);
            }
        }
    }
}

impl Exec for BreakStatement {
    fn exec(&self, _ctx: &mut Context) -> Result<Flow, E> {
        Ok(Flow::Break)
    }
}

impl Exec for ContinueStatement {
    fn exec(&self, _ctx: &mut Context) -> Result<Flow, E> {
        Ok(Flow::Continue)
    }
}

impl Exec for ReturnStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        if let Some(e) = &self.expression {
            let inst = e.eval_value(ctx)?;
            Ok(Flow::Return(Some(inst)))
        } else {
            Ok(Flow::Return(None))
        }
    }
}

impl Exec for DiscardStatement {
    fn exec(&self, _ctx: &mut Context) -> Result<Flow, E> {
        Err(E::DiscardInConst)
    }
}

impl Exec for FunctionCallStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        let ty = ctx.source.resolve_ty(&self.call.ty);
        let fn_name = ty.ident.to_string();

        let is_must_use = match ctx.source.decl(&fn_name) {
            Some(GlobalDeclaration::Function(decl)) => decl.contains_attribute(&Attribute::MustUse),
            Some(GlobalDeclaration::Struct(_)) => true,
            Some(_) => return Err(E::NotCallable(fn_name)),
            None => {
                if is_ctor(&fn_name) {
                    true
                } else {
                    return Err(E::UnknownFunction(fn_name));
                }
            }
        };

        if is_must_use {
            return Err(E::MustUse(fn_name));
        }

        self.call.exec(ctx).map(|_| Flow::Next)
    }
}

fn exec_fn(
    decl: &Function,
    tplt: Option<Vec<TpltParam>>,
    args: Vec<Instance>,
    ctx: &mut Context,
) -> Result<Option<Instance>, E> {
    let fn_name = decl.ident.to_string();

    if ctx.stage == ShaderStage::Const && !decl.contains_attribute(&Attribute::Const) {
        return Err(E::NotConst(decl.ident.to_string()));
    }

    if decl.body.contains_attribute(&ATTR_INTRINSIC) {
        let call_res = call_builtin_fn(&fn_name, tplt.as_deref(), &args, ctx.stage)?;
        return Ok(call_res);
    }

    if args.len() != decl.parameters.len() {
        return Err(E::ParamCount(
            decl.ident.to_string(),
            decl.parameters.len(),
            args.len(),
        ));
    }

    let ret_ty = decl
        .return_type
        .as_ref()
        .map(|expr| ty_eval_ty(expr, ctx))
        .transpose()?;

    let flow = with_scope!(ctx, {
        let args = args
            .iter()
            .zip(&decl.parameters)
            .map(|(arg, param)| {
                let param_ty = ty_eval_ty(&param.ty, ctx)?;
                arg.convert_to(&param_ty)
                    .ok_or_else(|| E::ParamType(param_ty.clone(), arg.ty()))
            })
            .collect::<Result<Vec<_>, _>>()
            .inspect_err(|_| ctx.set_err_decl_ctx(fn_name.clone()))?;

        for (a, p) in zip(args, &decl.parameters) {
            if !ctx.scope.add(p.ident.to_string(), a) {
                return Err(E::DuplicateDecl(p.ident.to_string()));
            }
        }

        let flow = function_scope!(ctx, {
            // the arguments must be in the same scope as the function body.
            compound_exec(&decl.body, ctx, CompoundScope::Transparent)
                .inspect_err(|_| ctx.set_err_decl_ctx(fn_name.clone()))
        })?;

        Ok(flow)
    })?;

    match (flow, ret_ty) {
        (flow @ (Flow::Break | Flow::Continue), _) => Err(E::FlowInFunction(flow)),
        (Flow::Return(Some(inst)), Some(ret_ty)) => inst
            .convert_to(&ret_ty)
            .ok_or(E::ReturnType(inst.ty(), fn_name.clone(), ret_ty))
            .map(Into::into)
            .inspect_err(|_| ctx.set_err_decl_ctx(fn_name)),
        (Flow::Return(Some(inst)), None) => Err(E::UnexpectedReturn(fn_name, inst.ty())),
        (Flow::Next | Flow::Return(None), Some(ret_ty)) => Err(E::NoReturn(fn_name, ret_ty)),
        (Flow::Next | Flow::Return(None), None) => Ok(None),
    }
}

impl Exec for FunctionCall {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        let ty = ctx.source.resolve_ty(&self.ty);
        let fn_name = ty.ident.to_string();

        let tplt = ty
            .template_args
            .as_ref()
            .map(|t| {
                t.iter()
                    .map(|arg| eval_tplt_arg(arg, ctx))
                    .collect::<Result<Vec<_>, _>>()
            })
            .transpose()?;

        let args = self
            .arguments
            .iter()
            .map(|a| a.eval_value(ctx))
            .collect::<Result<Vec<_>, _>>()?;

        if let Some(decl) = ctx.source.decl(&fn_name) {
            if let GlobalDeclaration::Function(decl) = decl {
                exec_fn(decl, tplt, args, ctx).map(Flow::Return)
            } else if let GlobalDeclaration::Struct(decl) = decl {
                let struct_ty = *decl.eval_ty(ctx)?.unwrap_struct();
                let inst = struct_ctor(&struct_ty, &args)?;
                Ok(Flow::Return(Some(Instance::from(inst))))
            } else {
                Err(E::NotCallable(fn_name))
            }
        } else if is_ctor(&fn_name) {
            let call_res = call_builtin_fn(&fn_name, tplt.as_deref(), &args, ctx.stage)?;
            Ok(Flow::Return(call_res))
        } else {
            Err(E::UnknownFunction(fn_name))
        }
    }
}

/// shader inputs passed to the entry point function.
/// user-defined inputs must be scalars, max. 16 bytes in size.
/// see <https://www.w3.org/TR/WGSL/#input-output-locations>
#[derive(Debug, Clone, Default)]
pub struct Inputs {
    pub builtins: HashMap<String, Instance>,
    pub user_defined: HashMap<u32, Instance>,
}

impl Inputs {
    /// Fill in all input builtin values with zero-initialized instances of the right type,
    /// for any shader stage.
    // TODO: this is not very useful as-is. A better implementation would populate the list
    // with only inputs relevant for a given entry shader stage (entry point type).
    pub fn new_zero_initialized() -> Self {
        Self {
            builtins: HashMap::from( [
    ("vertex_index", Type::U32),
    ("instance_index", Type::U32),
    ("position", Type::Vec(4, Box::new(Type::F32))),
    ("front_facing", Type::Bool),
    ("primitive_index", Type::U32), // primitive_index extension
    ("sample_index", Type::U32),
    ("sample_mask", Type::U32),
    ("local_invocation_id", Type::Vec(3, Box::new(Type::U32))),
    ("local_invocation_index", Type::U32),
    ("global_invocation_id", Type::Vec(3, Box::new(Type::U32))),
    ("global_invocation_index", Type::U32), // linear_indexing extension
    ("workgroup_id", Type::Vec(3, Box::new(Type::U32))),
    ("workgroup_index", Type::U32), // linear_indexing extension
    ("num_workgroups", Type::Vec(3, Box::new(Type::U32))),
    ("subgroup_invocation_id", Type::U32), // subgroups extension
    ("subgroup_size", Type::U32), // subgroups extension
    ("subgroup_id", Type::U32), // subgroups extension
    ("num_subgroups", Type::U32), // subgroups extension

    // naga extensions
    #[cfg(feature = "naga-ext")]
    ("barycentric", Type::U32),
    #[cfg(feature = "naga-ext")]
    ("barycentric_no_perspective", Type::U32),
    #[cfg(feature = "naga-ext")]
    ("view_index", Type::U32),

    // naga ray tracing
    #[cfg(feature = "naga-ext")]
    ("ray_invocation_id", Type::Vec(3, Box::new(Type::U32))),
    #[cfg(feature = "naga-ext")]
    ("num_ray_invocations", Type::Vec(3, Box::new(Type::U32))),
    #[cfg(feature = "naga-ext")]
    ("instance_custom_data", Type::U32),
    #[cfg(feature = "naga-ext")]
    ("geometry_index", Type::U32),
    #[cfg(feature = "naga-ext")]
    ("world_ray_origin", Type::Vec(3, Box::new(Type::F32))),
    #[cfg(feature = "naga-ext")]
    ("world_ray_direction", Type::Vec(3, Box::new(Type::F32))),
    #[cfg(feature = "naga-ext")]
    ("object_ray_origin", Type::Vec(3, Box::new(Type::F32))),
    #[cfg(feature = "naga-ext")]
    ("object_ray_direction", Type::Vec(3, Box::new(Type::F32))),
    #[cfg(feature = "naga-ext")]
    ("ray_t_min", Type::F32),
    #[cfg(feature = "naga-ext")]
    ("ray_t_current_max", Type::F32),
    #[cfg(feature = "naga-ext")]
    ("object_to_world", Type::Mat(4, 3, Box::new(Type::F32))),
    #[cfg(feature = "naga-ext")]
    ("world_to_object", Type::Mat(4, 3, Box::new(Type::F32))),
    #[cfg(feature = "naga-ext")]
    ("hit_kind", Type::U32),
]
    .map(|(key, ty)| (key.to_string(), Instance::zero_value(&ty).unwrap(/* SAFETY: these types can be zero-initialized */)))
            ),
            user_defined: Default::default(),
        }
    }
}

pub fn exec_entrypoint(
    entrypoint: &Function,
    inputs: Inputs,
    ctx: &mut Context,
) -> Result<Option<Instance>, E> {
    let fn_name = entrypoint.ident.to_string();

    let is_entrypoint = entrypoint
        .attributes
        .iter()
        .any(|attr| attr.node().is_entry_point());
    if !is_entrypoint {
        return Err(E::NotEntrypoint(fn_name));
    }

    let args = entrypoint
        .parameters
        .iter()
        .map(|p| {
            let param_ty = ty_eval_ty(&p.ty, ctx)?;
            let inst = if let Some(builtin) = p.attr_builtin() {
                // TODO: check that the builtin value is available in the entrypoint type
                // TODO: check that the builtin value has the right type
                inputs
                    .builtins
                    .get(&builtin.to_string())
                    .ok_or_else(|| E::MissingBuiltinInput(builtin, p.ident.to_string()))
                    .cloned()
            } else if let Some(location) = p.attr_location(ctx)? {
                let inst = inputs
                    .user_defined
                    .get(&location)
                    .ok_or_else(|| E::MissingUserInput(p.ident.to_string(), location))?
                    .clone();
                Ok(inst)
            } else {
                // TODO: struct of inputs is allowed
                Err(E::InvalidEntrypointParam(p.ident.to_string()))
            }?;

            inst.convert_to(&param_ty)
                .ok_or_else(|| E::ParamType(param_ty, inst.ty()))
        })
        .collect::<Result<Vec<_>, _>>()
        .inspect_err(|_| ctx.set_err_decl_ctx(fn_name.clone()))?;

    let ret_ty = entrypoint
        .return_type
        .as_ref()
        .map(|expr| ty_eval_ty(expr, ctx))
        .transpose()?;

    let flow = with_scope!(ctx, {
        for (a, p) in zip(args, &entrypoint.parameters) {
            if !ctx.scope.add(p.ident.to_string(), a) {
                return Err(E::DuplicateDecl(p.ident.to_string()));
            }
        }

        // the arguments must be in the same scope as the function body.
        let flow = compound_exec(&entrypoint.body, ctx, CompoundScope::Transparent)
            .inspect_err(|_| ctx.set_err_decl_ctx(fn_name.clone()))?;

        Ok(flow)
    })?;

    match (flow, ret_ty) {
        (flow @ (Flow::Break | Flow::Continue), _) => Err(E::FlowInFunction(flow)),
        (Flow::Return(Some(inst)), Some(ret_ty)) => inst
            .convert_to(&ret_ty)
            .ok_or(E::ReturnType(inst.ty(), fn_name.clone(), ret_ty))
            .map(Some)
            .inspect_err(|_| ctx.set_err_decl_ctx(fn_name)),
        (Flow::Return(Some(inst)), None) => Err(E::UnexpectedReturn(fn_name, inst.ty())),
        (Flow::Next | Flow::Return(None), Some(ret_ty)) => Err(E::NoReturn(fn_name, ret_ty)),
        (Flow::Next | Flow::Return(None), None) => Ok(None),
    }
}

impl Exec for ConstAssertStatement {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        with_stage!(ctx, ShaderStage::Const, {
            let expr = self.expression.eval_value(ctx)?;
            let cond = match expr {
                Instance::Literal(LiteralInstance::Bool(b)) => Ok(b),
                _ => Err(E::Type(Type::Bool, expr.ty())),
            }?;

            if cond {
                Ok(Flow::Next)
            } else {
                Err(E::ConstAssertFailure(self.expression.clone()))
            }
        })
    }
}

impl Exec for Declaration {
    fn exec(&self, ctx: &mut Context) -> Result<Flow, E> {
        if ctx.scope.local_contains(&self.ident.name()) {
            return Err(E::DuplicateDecl(self.ident.to_string()));
        }

        let ty = match (&self.ty, &self.initializer) {
            (None, None) => return Err(E::UntypedDecl),
            (None, Some(init)) => {
                let ty = init.eval_ty(ctx)?.loaded();
                if self.kind.is_const() {
                    ty // only const declarations can be of abstract type.
                } else {
                    ty.concretize()
                }
            }
            (Some(ty), _) => ty_eval_ty(ty, ctx)?,
        };

        let init = |ctx: &mut Context, stage: ShaderStage| {
            self.initializer
                .as_ref()
                .map(|init| {
                    let inst = with_stage!(ctx, stage, { init.eval_value(ctx) })?;
                    inst.convert_to(&ty)
                        .ok_or_else(|| E::Conversion(inst.ty(), ty.clone()))
                })
                .transpose()
        };

        let inst = match (self.kind, ctx.kind) {
            (DeclarationKind::Const, _) => init(ctx, ShaderStage::Const)?
                .ok_or_else(|| E::UninitConst(self.ident.to_string()))?,
            (DeclarationKind::Override, ScopeKind::Function) => return Err(E::OverrideInFn),
            (DeclarationKind::Let, ScopeKind::Function) => {
                init(ctx, ctx.stage)?.ok_or_else(|| E::UninitLet(self.ident.to_string()))?
            }
            (DeclarationKind::Var(a_s), ScopeKind::Function) => {
                if !matches!(a_s, Some((AddressSpace::Function, None)) | None) {
                    return Err(E::ForbiddenDecl(self.kind, ctx.kind));
                }
                let inst = init(ctx, ctx.stage)?
                    .map(Ok)
                    .unwrap_or_else(|| Instance::zero_value(&ty))?;

                RefInstance::new(inst, AddressSpace::Function, AccessMode::ReadWrite).into()
            }
            (DeclarationKind::Override, ScopeKind::Module) => {
                if ctx.stage == ShaderStage::Const {
                    Instance::Opaque(ty)
                } else if let Some(inst) = ctx.overridable(&self.ident.name()) {
                    inst.convert_to(&ty)
                        .ok_or_else(|| E::Conversion(inst.ty(), ty))?
                } else if let Some(inst) = init(ctx, ShaderStage::Override)? {
                    inst
                } else {
                    return Err(E::UninitOverride(self.ident.to_string()));
                }
            }
            (DeclarationKind::Let, ScopeKind::Module) => return Err(E::LetInMod),
            (DeclarationKind::Var(as_am), ScopeKind::Module) => {
                let (a_s, a_m) = match as_am {
                    Some((a_s, Some(a_m))) => (a_s, a_m),
                    Some((a_s, None)) => (a_s, a_s.default_access_mode()),
                    None => (AddressSpace::Handle, AccessMode::Read),
                };
                if ctx.stage == ShaderStage::Const && ctx.kind == ScopeKind::Module {
                    Instance::Opaque(Type::Ref(a_s, Box::new(ty), a_m))
                } else {
                    match a_s {
                        AddressSpace::Function => {
                            return Err(E::ForbiddenDecl(self.kind, ctx.kind));
                        }
                        AddressSpace::Private => {
                            // the initializer for a private variable must be a const- or override-expression
                            let inst = if let Some(inst) = init(ctx, ShaderStage::Override)? {
                                inst
                            } else {
                                Instance::zero_value(&ty)?
                            };

                            RefInstance::new(inst, a_s, a_m).into()
                        }
                        AddressSpace::Uniform => {
                            if self.initializer.is_some() {
                                return Err(E::ForbiddenInitializer(a_s));
                            }
                            let (group, binding) = self.attr_group_binding(ctx)?;
                            let inst = ctx
                                .resource(group, binding)
                                .ok_or(E::MissingResource(group, binding))?;
                            if inst.ty != ty {
                                return Err(E::Type(ty, inst.ty.clone()));
                            }
                            if inst.space != AddressSpace::Uniform {
                                return Err(E::AddressSpace(a_s, inst.space));
                            }
                            if inst.access != AccessMode::Read {
                                return Err(E::AccessMode(AccessMode::Read, inst.access));
                            }
                            inst.clone().into()
                        }
                        AddressSpace::Storage => {
                            if self.initializer.is_some() {
                                return Err(E::ForbiddenInitializer(a_s));
                            }
                            let Some(ty) = &self.ty else {
                                return Err(E::UntypedDecl);
                            };
                            let ty = ty_eval_ty(ty, ctx)?;
                            let (group, binding) = self.attr_group_binding(ctx)?;
                            let inst = ctx
                                .resource(group, binding)
                                .ok_or(E::MissingResource(group, binding))?;
                            if ty != inst.ty {
                                return Err(E::Type(ty, inst.ty.clone()));
                            }
                            if inst.space != AddressSpace::Storage {
                                return Err(E::AddressSpace(a_s, inst.space));
                            }
                            if inst.access != a_m {
                                return Err(E::AccessMode(a_m, inst.access));
                            }
                            inst.clone().into()
                        }
                        AddressSpace::Workgroup => {
                            if self.initializer.is_some() {
                                return Err(E::ForbiddenInitializer(a_s));
                            }

                            // the initial value for a workgroup variable is the zero-value.
                            // except for atomics and composite types containing atomics,
                            // which are not constructible, but are storable.
                            let inst = Instance::storable_zero_value(&ty)?;
                            RefInstance::new(inst, a_s, a_m).into()
                        }
                        AddressSpace::Handle => todo!("handle address space"),
                        AddressSpace::Immediate => todo!("immediate address space"),
                        #[cfg(feature = "naga-ext")]
                        AddressSpace::TaskPayload => todo!("task_payload address space"),
                        #[cfg(feature = "naga-ext")]
                        AddressSpace::RayPayload => todo!("ray_payload address space"),
                        #[cfg(feature = "naga-ext")]
                        AddressSpace::IncomingRayPayload => {
                            todo!("incoming_ray_payload address space")
                        }
                    }
                }
            }
        };

        if ctx.scope.add(self.ident.to_string(), inst) {
            Ok(Flow::Next)
        } else {
            Err(E::DuplicateDecl(self.ident.to_string()))
        }
    }
}
