<robot name='r'><!-- c --><group name='g'><joint name='j'/></group><disable_collisions link1='a' link2='b' reason='Adjacent'/></robot>
