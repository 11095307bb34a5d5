fn main() {
    print!(
        "{}",
        model_description::writer::to_xml(&model_description::sample::sample())
    );
}
