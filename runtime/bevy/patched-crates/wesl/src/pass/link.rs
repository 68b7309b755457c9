use wgsl_parse::{SyntaxNode, syntax::TranslationUnit};

use crate::pass::{self, Module, UsedItems};

/// Merge all declarations into a single module.
///
/// If `used_items` is set, the final module includes only used items. Otherwise, it
/// includes all declarations.
pub fn link(modules: &[Module], used_items: Option<&UsedItems>) -> TranslationUnit {
    let mut result = TranslationUnit::default();
    for module in modules {
        if let Some(used_items) = &used_items {
            result.global_declarations.extend(
                module
                    .syntax
                    .global_declarations
                    .iter()
                    .filter(|decl| {
                        decl.is_const_assert()
                            || decl
                                .ident()
                                .is_some_and(|id| used_items.get_ident(&module.path, &id).is_some())
                    })
                    .cloned(),
            );
        } else {
            result
                .global_declarations
                .extend(module.syntax.global_declarations.clone());
        }
        result
            .global_directives
            .extend(module.syntax.global_directives.clone());
    }

    pass::strip_visibility(&mut result);

    // TODO: <https://github.com/webgpu-tools/wesl-spec/issues/71>
    // currently the behavior is:
    // * include all directives used (if strip)
    // * include all directives (if not strip)
    result.global_directives.dedup();

    result
}
