<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence>
      <Action ID="Movcv" arg0="{vvote}" arg1="0">
    </ReactiveSequence>
  </BehaviorTree>
</root>
